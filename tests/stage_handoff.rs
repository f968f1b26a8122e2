//! The simulate stage starts from the voxelize stage's `particles.bin` when that stage's run is
//! complete and current: the outputs are bitwise those of a simulate run that rebuilds the
//! particles, a stale run is rebuilt (and `-v` says so), and a corrupt file is an error.

mod common;

use common::{exe, root, solver_without_wall_times, temp_dir};
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The 2D girder fixture at d₀ = 0.01: 2000 fluid + 704 wall particles, 3 steps.
const SHORT: [&str; 6] = [
    "--threads",
    "1",
    "--set",
    "resolution.d0=0.01",
    "--set",
    "simulate.end_time=0.02",
];
const CASE: &str = "mesh_girder_2d";

fn fixture() -> PathBuf {
    root().join("tests/data/config/good/mesh_girder_2d.yaml")
}

fn washout(out: &Path, args: &[&str]) -> Output {
    Command::new(exe())
        .arg("--out")
        .arg(out)
        .args(args)
        .args(SHORT)
        .output()
        .expect("cannot start the washout binary")
}

fn ok(o: &Output) -> String {
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn simulate(out: &Path) -> Output {
    washout(out, &["-v", "simulate", fixture().to_str().unwrap()])
}

fn stage_dir(out: &Path, stage: &str) -> PathBuf {
    out.join(CASE).join(stage)
}

fn input_hash(out: &Path) -> String {
    let text = fs::read_to_string(stage_dir(out, "simulate").join("stage.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v["input_hash"].as_str().unwrap().to_owned()
}

/// Every file of the two simulate folders is the same, byte for byte (solver.csv without its
/// wall times); stage.json differs by the input hash only.
fn assert_same_outputs(a: &Path, b: &Path) {
    let (a, b) = (stage_dir(a, "simulate"), stage_dir(b, "simulate"));
    let mut names: Vec<_> = fs::read_dir(&a)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n != "stage.json")
        .collect();
    names.sort();
    assert!(names.len() >= 8, "{names:?}");
    for name in names {
        let (fa, fb) = (a.join(&name), b.join(&name));
        if name == "solver.csv" {
            assert_eq!(
                solver_without_wall_times(&fa),
                solver_without_wall_times(&fb)
            );
        } else {
            let same = fs::read(&fa).unwrap() == fs::read(&fb).unwrap();
            assert!(same, "{} and {} differ", fa.display(), fb.display());
        }
    }
}

#[test]
fn simulate_after_voxelize_starts_from_the_particle_file_with_the_same_outputs() {
    let dir = temp_dir("handoff-same");
    let (alone, piped) = (dir.join("alone"), dir.join("piped"));
    let said = ok(&simulate(&alone));
    assert!(
        said.contains("rebuilding the particles from the case") && said.contains("no complete"),
        "{said}"
    );
    let pipeline = dir.join("pipeline.yaml");
    let text = format!(
        "version: 1\ncase: {}\nstages: [voxelize, simulate]\n",
        fixture().display()
    );
    fs::write(&pipeline, text).unwrap();
    let said = ok(&washout(&piped, &["-v", "run", pipeline.to_str().unwrap()]));
    let particles = stage_dir(&piped, "voxelize").join("particles.bin");
    assert!(
        said.contains(&format!(
            "starting from the voxelize stage's {}",
            particles.display()
        )),
        "{said}"
    );
    assert_same_outputs(&alone, &piped);
    // The particle file's checksum is an input of the simulate stage.
    assert_ne!(input_hash(&alone), input_hash(&piped));
}

#[test]
fn a_voxelize_run_of_other_inputs_is_not_used() {
    let out = temp_dir("handoff-stale");
    let case = fixture();
    let case = case.to_str().unwrap();
    ok(&washout(
        &out,
        &["voxelize", case, "--set", "fluid.density=999"],
    ));
    let said = ok(&simulate(&out));
    assert!(
        said.contains("rebuilding the particles") && said.contains("other inputs"),
        "{said}"
    );
    fs::remove_file(stage_dir(&out, "voxelize").join("stage.json")).unwrap();
    let said = ok(&simulate(&out));
    assert!(said.contains("no complete voxelize run"), "{said}");
}

#[test]
fn a_corrupt_particle_file_is_an_error_naming_it_not_a_rebuild() {
    let out = temp_dir("handoff-corrupt");
    ok(&washout(&out, &["voxelize", fixture().to_str().unwrap()]));
    let particles = stage_dir(&out, "voxelize").join("particles.bin");
    let mut bytes = fs::read(&particles).unwrap();
    let middle = bytes.len() / 2;
    bytes[middle] ^= 0x10;
    fs::write(&particles, bytes).unwrap();
    let o = simulate(&out);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains(&format!("{}: checksum mismatch", particles.display())),
        "{err}"
    );
    assert!(!stage_dir(&out, "simulate").join("stage.json").exists());
}
