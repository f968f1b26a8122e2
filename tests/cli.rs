//! Integration tests of the `washout` command line: exit codes and one-line error messages,
//! the files of the simulate stage, stage skipping, reproducibility for a fixed thread count,
//! `check`, blow-ups and unwritable output folders. Every run is a few steps (< 1 s).

mod common;

use common::{exe, root, solver_without_wall_times, temp_dir};
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use washout::io::{read_csv, read_pvd, read_vtu};

/// A short hydrostatic run: 200 fluid particles, 5 steps, 2 frames.
const SHORT: [&str; 4] = [
    "--set",
    "simulate.end_time=0.05",
    "--set",
    "resolution.d0=0.05",
];

/// Run the binary in `cwd` with `args`.
fn washout(cwd: &Path, args: &[&str]) -> Output {
    Command::new(exe())
        .current_dir(cwd)
        .args(args)
        .output()
        .expect("cannot start the washout binary")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn describe(o: &Output) -> String {
    format!(
        "status {:?}\n--- stdout\n{}--- stderr\n{}",
        o.status.code(),
        stdout(o),
        stderr(o)
    )
}

/// Assert success and return stdout.
fn ok(o: &Output) -> String {
    assert_eq!(o.status.code(), Some(0), "{}", describe(o));
    stdout(o)
}

/// Assert exit code `code` and a single `error: ` line on stderr; return that line.
fn fails(o: &Output, code: i32) -> String {
    assert_eq!(o.status.code(), Some(code), "{}", describe(o));
    let err = stderr(o);
    let line = err.trim_end_matches('\n');
    assert!(!line.contains('\n'), "error is not one line:\n{err}");
    assert!(line.starts_with("error: "), "{err}");
    line.to_owned()
}

/// No OS error (or any other clause) is printed twice.
fn assert_no_repeated_cause(msg: &str) {
    let parts: Vec<&str> = msg.split(": ").collect();
    for w in parts.windows(2) {
        assert_ne!(w[0], w[1], "repeated clause in: {msg}");
    }
}

fn copy_case(name: &str, dir: &Path) -> PathBuf {
    let dst = dir.join(name);
    fs::copy(root().join("cases").join(name), &dst).unwrap();
    dst
}

/// Every file below `dir` whose name marks an unfinished atomic write.
fn temp_leftovers(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = fs::read_dir(&d) else {
            continue;
        };
        for e in entries {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p.clone());
            }
            if p.file_name().unwrap().to_string_lossy().contains(".tmp-") {
                found.push(p);
            }
        }
    }
    found
}

fn stage_json(dir: &Path) -> serde_json::Value {
    let text = fs::read_to_string(dir.join("stage.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

/// Check fluid.pvd of `dir`: times strictly increasing, every frame loads with the fluid
/// fields and `n` points (when given). Returns the entries.
fn check_frames(dir: &Path, n: Option<usize>, dim: usize) -> Vec<(f64, String)> {
    let frames = read_pvd(&dir.join("fluid.pvd")).unwrap();
    assert!(!frames.is_empty());
    for w in frames.windows(2) {
        assert!(w[1].0 > w[0].0, "times not increasing: {frames:?}");
    }
    for (t, file) in &frames {
        let path = dir.join(file);
        assert!(
            path.is_file(),
            "{} listed at t = {t} is missing",
            path.display()
        );
        let cloud = read_vtu(&path).unwrap_or_else(|e| panic!("{e}"));
        if let Some(n) = n {
            assert_eq!(cloud.points.len(), n, "{file}");
        }
        for name in ["velocity", "pressure", "density", "free_surface", "id"] {
            let f = cloud
                .fields
                .iter()
                .find(|f| f.name == name)
                .unwrap_or_else(|| panic!("{file}: no field {name}"));
            assert_eq!(f.values.len(), f.components * cloud.points.len());
        }
        if dim == 2 {
            assert!(cloud.points.iter().all(|p| p[1] == 0.0), "{file}: y != 0");
        }
    }
    frames
}

// 1. Bad input: exit code 2 and one line naming the file and the key/line.

/// A PMS body is its particles: one too small for the lattice to put two inside is a set-up
/// error that names the wall and what to change (no panic, no output folder).
#[test]
fn pms_body_without_particles() {
    let dir = temp_dir("cli-pms-empty");
    copy_case("qiu_falling_2d.yaml", &dir);
    let args = [
        "-q",
        "simulate",
        "qiu_falling_2d.yaml",
        "--set",
        "resolution.d0=0.05",
    ];
    let msg = fails(&washout(&dir, &args), 2);
    assert!(
        msg.starts_with(
            "error: qiu_falling_2d.yaml: walls[1] (solid): a PMS body is its particles"
        ),
        "{msg}"
    );
    assert!(msg.contains("reduce resolution.d0"), "{msg}");
    assert!(!dir.join("outputs/qiu_falling_2d").exists());
}

#[test]
fn malformed_yaml() {
    let dir = temp_dir("cli-malformed");
    fs::write(
        dir.join("bad.yaml"),
        "version: 1\ncase: x\ndimension: 2\nfluid: [\n",
    )
    .unwrap();
    let msg = fails(&washout(&dir, &["-q", "simulate", "bad.yaml"]), 2);
    assert!(msg.starts_with("error: bad.yaml:4: "), "{msg}");
    assert!(msg.contains("bracket"), "{msg}");
}

#[test]
fn unknown_key() {
    let dir = temp_dir("cli-unknown");
    let text = fs::read_to_string(root().join("cases/hydrostatic_2d.yaml")).unwrap();
    let (line, _) = text
        .lines()
        .enumerate()
        .find(|(_, l)| l.starts_with("  beta:"))
        .unwrap();
    let text = text.replace("  beta: 0.8\n", "  beta: 0.8\n  bogus: 1\n");
    fs::write(dir.join("unk.yaml"), text).unwrap();
    let msg = fails(&washout(&dir, &["-q", "simulate", "unk.yaml"]), 2);
    let expected = format!("error: unk.yaml:{}: simulate.bogus: unknown key", line + 2);
    assert!(msg.starts_with(&expected), "{msg}\nexpected: {expected}");
    assert!(msg.contains("alpha"), "should list the known keys: {msg}");
}

#[test]
fn value_out_of_range() {
    let dir = temp_dir("cli-range");
    copy_case("hydrostatic_2d.yaml", &dir);
    let o = washout(
        &dir,
        &[
            "-q",
            "simulate",
            "hydrostatic_2d.yaml",
            "--set",
            "simulate.alpha=1.5",
        ],
    );
    let msg = fails(&o, 2);
    assert_eq!(
        msg,
        "error: --set simulate.alpha=1.5: simulate.alpha: expected a number in [0, 1], got 1.5"
    );
    assert!(!dir.join("outputs").exists(), "nothing should be written");
}

#[test]
fn bad_set_path() {
    let dir = temp_dir("cli-setpath");
    copy_case("hydrostatic_2d.yaml", &dir);
    let run = |set: &str| {
        let o = washout(
            &dir,
            &["-q", "simulate", "hydrostatic_2d.yaml", "--set", set],
        );
        fails(&o, 2)
    };
    let msg = run("simulate.nope=1");
    assert!(
        msg.starts_with("error: --set simulate.nope=1: simulate.nope: unknown key"),
        "{msg}"
    );
    let msg = run("simulate..alpha=1");
    assert!(
        msg.starts_with("error: --set simulate..alpha=1: ") && msg.contains("empty key"),
        "{msg}"
    );
    let msg = run("simulate.alpha");
    assert!(
        msg.starts_with("error: --set simulate.alpha: ") && msg.contains("PATH=VALUE"),
        "{msg}"
    );
    assert!(!dir.join("outputs").exists(), "nothing should be written");
}

#[test]
fn missing_file() {
    let dir = temp_dir("cli-missing");
    for cmd in ["simulate", "check", "run"] {
        let msg = fails(&washout(&dir, &["-q", cmd, "missing.yaml"]), 2);
        assert!(
            msg.starts_with("error: missing.yaml: cannot read: "),
            "{cmd}: {msg}"
        );
        assert_eq!(msg.matches("os error").count(), 1, "{cmd}: {msg}");
        assert_no_repeated_cause(&msg);
    }
    // A pipeline whose case does not exist names the pipeline's `case` key.
    fs::write(
        dir.join("pipeline.yaml"),
        "version: 1\ncase: cases/none.yaml\nstages: [simulate]\n",
    )
    .unwrap();
    let msg = fails(&washout(&dir, &["-q", "run", "pipeline.yaml"]), 2);
    assert!(msg.starts_with("error: pipeline.yaml:2: case: "), "{msg}");
    assert!(msg.contains("none.yaml"), "{msg}");
}

#[test]
fn fluid_region_overlapping_a_wall() {
    let dir = temp_dir("cli-overlap");
    fs::write(
        dir.join("overlap.yaml"),
        "version: 1
case: overlap
dimension: 2
fluid:
  regions:
    - min: [0.0, 0.0]
      max: [1.0, 0.5]
walls:
  - tank: { min: [0.0, 0.0], max: [1.0, 1.3], open_top: true }
  - box: { min: [0.4, 0.0], max: [0.6, 0.5] }
resolution:
  d0: 0.05
simulate:
  end_time: 0.05
",
    )
    .unwrap();
    for cmd in ["simulate", "check"] {
        let msg = fails(&washout(&dir, &["-q", cmd, "overlap.yaml"]), 2);
        assert!(
            msg.starts_with("error: overlap.yaml: fluid.regions[0] overlaps walls[1]"),
            "{cmd}: {msg}"
        );
        assert!(msg.contains("carve: true"), "{msg}");
    }
    assert!(!dir.join("outputs/overlap/simulate/stage.json").exists());
    // A set-up error leaves no folder behind.
    assert!(!dir.join("outputs/overlap").exists());
}

// 2. The files of the simulate stage.

#[test]
fn simulate_writes_the_stage_files() {
    let dir = temp_dir("cli-files");
    copy_case("hydrostatic_2d.yaml", &dir);
    let mut args = vec!["simulate", "hydrostatic_2d.yaml", "--out", "out"];
    args.extend(SHORT);
    let text = ok(&washout(&dir, &args));
    assert!(text.contains("200 fluid + 244 wall particles"), "{text}");
    let stage = dir.join("out/hydrostatic_2d/simulate");

    let json = stage_json(&stage);
    assert_eq!(json["complete"], true, "{json}");
    let run = &json["run"];
    let fluid = run["fluid_particles"].as_u64().unwrap() as usize;
    assert_eq!(fluid, 200);
    let steps = run["steps"].as_u64().unwrap() as usize;
    assert!(steps >= 1, "{json}");

    let frames = check_frames(&stage, Some(fluid), 2);
    assert_eq!(frames[0].0, 0.0);
    assert!((frames.last().unwrap().0 - 0.05).abs() < 1e-9, "{frames:?}");
    assert_eq!(run["frames"].as_u64().unwrap() as usize, frames.len());

    let walls = read_vtu(&stage.join("walls.vtu")).unwrap();
    assert_eq!(
        walls.points.len(),
        run["wall_particles"].as_u64().unwrap() as usize
    );
    let markers = read_vtu(&stage.join("markers.vtu")).unwrap();
    assert!(!markers.points.is_empty());
    for (name, cloud) in [("walls", &walls), ("markers", &markers)] {
        assert!(cloud.points.iter().all(|p| p[1] == 0.0), "{name}: y != 0");
    }

    let (header, rows) = read_csv(&stage.join("solver.csv")).unwrap();
    assert_eq!(&header[..2], ["t", "dt"], "{header:?}");
    let col = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("solver.csv has no {name}: {header:?}"))
    };
    let (it, res, conv) = (col("iterations"), col("residual"), col("converged"));
    assert!(it < res && res < conv, "{header:?}");
    assert_eq!(rows.len(), steps);
    for r in &rows {
        assert!(r.iter().all(|v| v.is_finite()), "{r:?}");
        assert!(r[1] > 0.0 && r[it] >= 0.0 && r[conv] == 1.0, "{r:?}");
    }
    for w in rows.windows(2) {
        assert!(w[1][0] > w[0][0]);
    }

    let solver_times: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    let (header, rows) = read_csv(&stage.join("gauges.csv")).unwrap();
    assert_eq!(header, ["t", "p_bottom", "level"]);
    let probes = probe_times(&solver_times, 1e-3);
    assert_eq!(rows.iter().map(|r| r[0]).collect::<Vec<_>>(), probes);
    for r in &rows {
        assert!(r.iter().all(|v| v.is_finite()), "{r:?}");
    }
    let (header, rows) = read_csv(&stage.join("forces.csv")).unwrap();
    assert_eq!(
        header,
        [
            "t",
            "wall0_Fx",
            "wall0_Fz",
            "wall0_My",
            "wall0_Fx_p",
            "wall0_Fz_p",
            "wall0_Fx_v",
            "wall0_Fz_v",
            "wall0_Fx_s",
            "wall0_Fz_s",
            "wall0_My_s"
        ]
    );
    assert_eq!(rows.iter().map(|r| r[0]).collect::<Vec<_>>(), probes);
    assert!(rows.iter().flatten().all(|v| v.is_finite()));
    assert!(temp_leftovers(&dir).is_empty());
}

// 3. Stage skipping.

#[test]
fn run_skips_an_up_to_date_stage() {
    let dir = temp_dir("cli-skip");
    fs::create_dir(dir.join("cases")).unwrap();
    copy_case("hydrostatic_2d.yaml", &dir.join("cases"));
    fs::write(
        dir.join("pipeline.yaml"),
        "version: 1\ncase: cases/hydrostatic_2d.yaml\nstages: [simulate]\n",
    )
    .unwrap();
    let stage = dir.join("out/hydrostatic_2d/simulate");
    let mut args = vec!["run", "pipeline.yaml", "--out", "out"];
    args.extend(SHORT);
    let ran =
        |text: &str| text.contains("fluid + 244 wall particles") && !text.contains("up to date");

    let first = ok(&washout(&dir, &args));
    assert!(ran(&first), "{first}");
    let marker = fs::read(stage.join("stage.json")).unwrap();

    let second = ok(&washout(&dir, &args));
    assert!(second.contains("up to date"), "{second}");
    assert!(!ran(&second), "{second}");
    assert_eq!(fs::read(stage.join("stage.json")).unwrap(), marker);

    let mut changed = args.clone();
    changed.extend(["--set", "simulate.beta=0.7"]);
    let third = ok(&washout(&dir, &changed));
    assert!(ran(&third), "a changed --set must rerun the stage: {third}");
    let fourth = ok(&washout(&dir, &changed));
    assert!(fourth.contains("up to date"), "{fourth}");

    // Editing the case file also reruns it.
    let case = dir.join("cases/hydrostatic_2d.yaml");
    let text = fs::read_to_string(&case).unwrap();
    fs::write(&case, text.replace("alpha: 0.1", "alpha: 0.2")).unwrap();
    let fifth = ok(&washout(&dir, &changed));
    assert!(ran(&fifth), "an edited case must rerun the stage: {fifth}");

    // `simulate` always runs.
    let mut sim = vec!["simulate", "cases/hydrostatic_2d.yaml", "--out", "out"];
    sim.extend(SHORT);
    sim.extend(["--set", "simulate.beta=0.7"]);
    let sixth = ok(&washout(&dir, &sim));
    assert!(ran(&sixth), "{sixth}");
    check_frames(&stage, Some(200), 2);
}

// 4. Reproducibility for a fixed thread count.

fn frame_files(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("fluid_") && n.ends_with(".vtu"))
        .collect();
    names.sort();
    names
}

/// A shorter rerun into the same folder leaves only its own frames, all listed in the pvd.
#[test]
fn rerun_removes_stale_frames() {
    let dir = temp_dir("cli-stale");
    copy_case("hydrostatic_2d.yaml", &dir);
    let base = [
        "simulate",
        "hydrostatic_2d.yaml",
        "--out",
        "out",
        "-q",
        "--set",
        "resolution.d0=0.05",
    ];
    let mut long = base.to_vec();
    long.extend([
        "--set",
        "simulate.end_time=0.06",
        "--set",
        "output.frame_interval=0.01",
    ]);
    ok(&washout(&dir, &long));
    let sim = dir.join("out/hydrostatic_2d/simulate");
    let before = frame_files(&sim).len();
    let mut short = base.to_vec();
    short.extend([
        "--set",
        "simulate.end_time=0.02",
        "--set",
        "output.frame_interval=0.01",
    ]);
    ok(&washout(&dir, &short));
    let after = frame_files(&sim);
    let listed = washout::io::read_pvd(&sim.join("fluid.pvd")).unwrap();
    assert!(
        after.len() < before,
        "{} frames before, {} after",
        before,
        after.len()
    );
    assert_eq!(
        after,
        listed.iter().map(|e| e.1.clone()).collect::<Vec<_>>()
    );
}

fn assert_reproducible(threads: &str) {
    let dir = temp_dir(&format!("cli-repro{threads}"));
    let case = root().join("cases/dam_break_2d.yaml");
    let case = case.to_str().unwrap();
    let stages: Vec<PathBuf> = ["a", "b"]
        .iter()
        .map(|out| {
            let o = washout(
                &dir,
                &[
                    "-q",
                    "simulate",
                    case,
                    "--threads",
                    threads,
                    "--out",
                    out,
                    "--set",
                    "resolution.d0=0.05",
                    "--set",
                    "simulate.end_time=0.1",
                ],
            );
            ok(&o);
            dir.join(out).join("dam_break_2d/simulate")
        })
        .collect();
    let (a, b) = (&stages[0], &stages[1]);
    assert_eq!(
        stage_json(a)["run"]["threads"].as_u64(),
        threads.parse().ok()
    );
    let frames = frame_files(a);
    assert!(frames.len() >= 3, "{frames:?}");
    assert_eq!(frames, frame_files(b));
    for f in frames.iter().map(String::as_str).chain([
        "fluid.pvd",
        "walls.vtu",
        "markers.vtu",
        "gauges.csv",
        "forces.csv",
    ]) {
        assert!(
            fs::read(a.join(f)).unwrap() == fs::read(b.join(f)).unwrap(),
            "{f} differs between two runs with --threads {threads}"
        );
    }
    assert_eq!(
        solver_without_wall_times(&a.join("solver.csv")),
        solver_without_wall_times(&b.join("solver.csv")),
        "solver.csv differs between two runs with --threads {threads}"
    );
}

#[test]
fn reproducible_with_one_thread() {
    assert_reproducible("1");
}

#[test]
fn reproducible_with_two_threads() {
    assert_reproducible("2");
}

// 5. check.

/// The estimated step count of `check` output.
fn estimated_steps(text: &str) -> u64 {
    let after = text
        .split("about ")
        .nth(1)
        .unwrap_or_else(|| panic!("no step estimate in:\n{text}"));
    let n = after.split(' ').next().unwrap();
    assert!(after[n.len()..].starts_with(" steps"), "{text}");
    n.parse().unwrap_or_else(|_| panic!("{n:?} in:\n{text}"))
}

#[test]
fn check_a_case() {
    let dir = temp_dir("cli-check");
    copy_case("hydrostatic_2d.yaml", &dir);
    let mut args = vec!["check", "hydrostatic_2d.yaml", "--out", "out"];
    args.extend(SHORT);
    let text = ok(&washout(&dir, &args));
    assert!(
        text.starts_with("hydrostatic_2d.yaml: 2D, d0 = 0.05 m"),
        "{text}"
    );
    assert!(text.contains("particles: 200 fluid + 244 wall"), "{text}");
    let steps = estimated_steps(&text);
    assert!(
        (1..=100).contains(&steps),
        "{steps} steps for 0.05 s:\n{text}"
    );
    // Longer runs cost more steps.
    let long = ok(&washout(
        &dir,
        &["check", "hydrostatic_2d.yaml", "--out", "out"],
    ));
    assert!(long.contains("particles: 800 fluid"), "{long}");
    assert!(estimated_steps(&long) > 100 * steps, "{long}");
    assert!(!dir.join("out").exists(), "check must not write outputs");
}

/// `calibrate` takes the main job's pipeline (its case's still tank) and writes nothing.
#[test]
fn calibrate_the_pipelines_case() {
    let dir = temp_dir("cli-calibrate");
    let out = dir.join("out");
    let o = washout(
        &root(),
        &[
            "calibrate",
            "pipeline.yaml",
            "--steps",
            "2",
            "--alphas",
            "0,0.1",
            "--out",
            out.to_str().unwrap(),
        ],
    );
    let text = ok(&o);
    assert!(
        text.starts_with("calibrate cases/surge_washout_2d.yaml: its still tank"),
        "{text}"
    );
    assert!(text.contains("2 steps per α"), "{text}");
    assert_eq!(
        text.lines().filter(|l| l.starts_with("  0.")).count(),
        2,
        "{text}"
    );
    assert!(!out.exists(), "calibrate must not write outputs");
}

/// A gauge under the floor is named, with what it will read, also deeper than the floor's
/// wall particles (0.075 m at the case's d₀); the same gauge on the face is not.
#[test]
fn check_names_a_gauge_inside_a_wall() {
    let dir = temp_dir("cli-check-gauge");
    copy_case("hydrostatic_2d.yaml", &dir);
    let run = |z: &str| {
        let gauges = format!("output.gauges=[{{name: level, kind: level, at: [0.25, {z}]}}]");
        let args = [
            "check",
            "hydrostatic_2d.yaml",
            "--set",
            &gauges,
            "--set",
            "simulate.end_time=0.05",
        ];
        ok(&washout(&dir, &args))
    };
    let under = run("-0.12");
    assert!(
        under.contains(
            "warning: output.gauges[0] (level): the point [0.25, -0.12] lies 0.1200 m inside walls[0]"
        ) && under.contains("reads its own point (a dry bed)"),
        "{under}"
    );
    let on = run("0.0");
    assert!(!on.contains("output.gauges"), "{on}");
}

#[test]
fn check_a_pipeline() {
    // The project's own pipeline.yaml.
    let dir = temp_dir("cli-check-pipeline");
    let out = dir.join("out");
    let o = washout(
        &root(),
        &["check", "pipeline.yaml", "--out", out.to_str().unwrap()],
    );
    let text = ok(&o);
    assert!(
        text.starts_with("cases/surge_washout_2d.yaml: 2D"),
        "{text}"
    );
    assert!(text.contains(" fluid + "), "{text}");
    assert!(estimated_steps(&text) > 0);
    // A pipeline in another folder, with --set applied to its case.
    fs::create_dir(dir.join("cases")).unwrap();
    copy_case("hydrostatic_2d.yaml", &dir.join("cases"));
    fs::write(
        dir.join("pipeline.yaml"),
        "version: 1\ncase: cases/hydrostatic_2d.yaml\n",
    )
    .unwrap();
    let mut args = vec!["check", "pipeline.yaml", "--out", "out"];
    args.extend(SHORT);
    let text = ok(&washout(&dir, &args));
    assert!(text.contains("particles: 200 fluid + 244 wall"), "{text}");
    assert!(estimated_steps(&text) > 0);
    assert!(!out.exists(), "check must not write outputs");
}

// 6. Blow-ups.

/// Parse `blow-up at step N (t = T s): QUANTITY: ...`.
fn blow_up(msg: &str) -> (u64, f64, String) {
    let rest = msg
        .strip_prefix("error: blow-up at step ")
        .unwrap_or_else(|| panic!("{msg}"));
    let (step, rest) = rest.split_once(" (t = ").unwrap();
    let (t, rest) = rest.split_once(" s): ").unwrap();
    let (quantity, _) = rest.split_once(": ").unwrap();
    (
        step.parse().unwrap(),
        t.parse().unwrap(),
        quantity.to_owned(),
    )
}

/// `simulate` of the dam break at d₀ = 0.1 in `dir` with `flags` and `--set` overrides.
fn dam_break_coarse(dir: &Path, flags: &[&str], sets: &[&str]) -> Output {
    let case = root().join("cases/dam_break_2d.yaml");
    let mut args: Vec<&str> = flags.to_vec();
    args.extend(["simulate", case.to_str().unwrap(), "--out", "out"]);
    for s in ["resolution.d0=0.1"].iter().chain(sets) {
        args.extend(["--set", s]);
    }
    washout(dir, &args)
}

fn dam_break_blow_up(tag: &str, sets: &[&str]) -> (String, PathBuf) {
    let dir = temp_dir(tag);
    let msg = fails(&dam_break_coarse(&dir, &["-q"], sets), 3);
    let stage = dir.join("out/dam_break_2d/simulate");
    assert!(
        !stage.join("stage.json").exists(),
        "a blown-up stage must not be marked complete"
    );
    assert!(temp_leftovers(&dir).is_empty());
    (msg, stage)
}

#[test]
fn blow_up_from_a_too_large_fixed_time_step() {
    let (msg, stage) = dam_break_blow_up(
        "cli-blowup-dt",
        &["simulate.end_time=2", "simulate.time_step.fixed=0.5"],
    );
    let (step, t, quantity) = blow_up(&msg);
    assert_eq!((step, t), (1, 0.5), "{msg}");
    assert_eq!(quantity, "position", "{msg}");
    assert!(msg.contains("left the domain"), "{msg}");
    let frames = check_frames(&stage, None, 2);
    assert_eq!(frames.len(), 1);
    assert!(read_vtu(&stage.join("walls.vtu")).is_ok());
}

#[test]
fn blow_up_from_the_speed_bound_keeps_earlier_frames() {
    let (msg, stage) = dam_break_blow_up(
        "cli-blowup-speed",
        &["simulate.end_time=1", "simulate.blow_up.max_speed=1.0"],
    );
    let (step, t, quantity) = blow_up(&msg);
    assert!(step > 1, "{msg}");
    assert_eq!(quantity, "speed", "{msg}");
    assert!(msg.contains("simulate.blow_up.max_speed"), "{msg}");
    let frames = check_frames(&stage, None, 2);
    assert!(frames.len() >= 2, "frames before the blow-up: {frames:?}");
    assert!(frames.last().unwrap().0 < t, "{frames:?} vs t = {t}");
    assert_eq!(frames.len(), frame_files(&stage).len(), "unlisted frames");
    // The tables hold the steps before the blow-up.
    let (_, rows) = read_csv(&stage.join("solver.csv")).unwrap();
    assert_eq!(rows.len() as u64, step - 1);
    assert!(rows.iter().flatten().all(|v| v.is_finite()));
    let probes = probe_times(&rows.iter().map(|r| r[0]).collect::<Vec<_>>(), 1e-3);
    for table in ["gauges.csv", "forces.csv"] {
        let (_, rows) = read_csv(&stage.join(table)).unwrap();
        assert_eq!(
            rows.iter().map(|r| r[0]).collect::<Vec<_>>(),
            probes,
            "{table}"
        );
    }
}

/// The times of the gauge and force rows for steps ending at `steps` (solver.csv) and
/// `output.probe_interval` = `every`: the first step, then the first step at or after each
/// multiple (none at t = 0, before the first pressure solve).
fn probe_times(steps: &[f64], every: f64) -> Vec<f64> {
    let mut out = Vec::new();
    let mut next = 0.0;
    for &t in steps {
        if t >= next - 1e-12 {
            out.push(t);
            while next <= t + 1e-12 {
                next += every;
            }
        }
    }
    out
}

// 7. Unwritable output.

#[test]
fn output_folder_below_a_regular_file() {
    let dir = temp_dir("cli-unwritable");
    copy_case("hydrostatic_2d.yaml", &dir);
    fs::write(dir.join("blocker"), b"keep").unwrap();
    let mut args = vec![
        "-q",
        "simulate",
        "hydrostatic_2d.yaml",
        "--out",
        "blocker/out",
    ];
    args.extend(SHORT);
    // An output I/O error: exit code 4.
    let msg = fails(&washout(&dir, &args), 4);
    assert!(msg.contains("blocker/out"), "{msg}");
    assert!(msg.contains("Not a directory"), "{msg}");
    assert_no_repeated_cause(&msg);
    assert_eq!(fs::read(dir.join("blocker")).unwrap(), b"keep");
    let mut left: Vec<String> = fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    left.sort();
    assert_eq!(left, ["blocker", "hydrostatic_2d.yaml"]);
}

#[test]
fn output_file_that_cannot_be_replaced() {
    // walls.vtu is occupied by a non-empty folder: the rename fails, exit 4, no temp file.
    let dir = temp_dir("cli-occupied");
    copy_case("hydrostatic_2d.yaml", &dir);
    let stage = dir.join("out/hydrostatic_2d/simulate");
    fs::create_dir_all(stage.join("walls.vtu/inside")).unwrap();
    let mut args = vec!["-q", "simulate", "hydrostatic_2d.yaml", "--out", "out"];
    args.extend(SHORT);
    let msg = fails(&washout(&dir, &args), 4);
    assert!(
        msg.contains("out/hydrostatic_2d/simulate/walls.vtu"),
        "{msg}"
    );
    assert_no_repeated_cause(&msg);
    assert!(
        temp_leftovers(&dir).is_empty(),
        "{:?}",
        temp_leftovers(&dir)
    );
    assert!(!stage.join("stage.json").exists());
    assert!(!stage.join("fluid.pvd").exists());
}

/// A fixed Δt above the stability limit of a step is reported once, naming the step, the Δt
/// and the limit; a fixed Δt below it is not.
#[test]
fn fixed_time_step_above_the_limit_is_warned_once() {
    let dir = temp_dir("cli-fixed-dt");
    let run = |dt: &str| {
        let fixed = format!("simulate.time_step.fixed={dt}");
        stderr(&dam_break_coarse(
            &dir,
            &[],
            &["simulate.end_time=0.1", &fixed],
        ))
    };
    // d₀ = 0.1, h = 0.15, at rest: the limit is min(0.25 √(h/g) = 0.031 s, time_step.max =
    // 0.01 s) = 0.01 s.
    let above = run("0.05");
    let warnings: Vec<&str> = above
        .lines()
        .filter(|l| l.contains("warning: step"))
        .collect();
    assert_eq!(warnings.len(), 1, "{above}");
    assert!(
        warnings[0].contains(
            "warning: step 1: the fixed Δt 5.000e-2 s exceeds the adaptive limit 1.000e-2 s"
        ),
        "{above}"
    );
    let below = run("0.005");
    assert!(!below.contains("warning: step"), "{below}");
}
