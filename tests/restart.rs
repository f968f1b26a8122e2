//! Checkpoint/restart of `washout simulate` (issue #2): a run killed by SIGKILL or stopped by
//! SIGINT and resumed writes bitwise the files of an uninterrupted run (one thread); damaged
//! checkpoints are refused, each with its own message; a write that fails for lack of space
//! leaves the earlier outputs and checkpoint usable.
//!
//! Compared: every frame, fluid.pvd, walls.vtu, markers.vtu, gauges.csv and forces.csv byte
//! for byte, and solver.csv without its wall-time columns (`wall_*`, measured, never
//! reproducible). Not compared: stage.json (timings) and the checkpoints (they hold timings).

mod common;

use common::{exe, root, solver_without_wall_times, temp_dir};
use std::fs;
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

/// A case and its `--set`s for a restart test.
struct Scene {
    case: &'static str,
    sets: &'static [&'static str],
}

/// A 2D dam break of 800 particles to t = 0.6 s (~130 steps, ~2.5 s on one thread), a frame
/// every 0.02 s, a checkpoint every 0.05 s.
const DAM: Scene = Scene {
    case: "dam_break_2d",
    sets: &[
        "--set",
        "resolution.d0=0.05",
        "--set",
        "simulate.end_time=0.6",
        "--set",
        "simulate.checkpoint.every_time=0.05",
        "--set",
        "output.frame_interval=0.02",
    ],
};

/// The inflow channel (issue #6) to t = 1.5 s (~450 steps, ~3 s on one thread): particles are
/// made and deleted across every checkpoint (every 0.1 s), frames every 0.02 s.
const INFLOW: Scene = Scene {
    case: "inflow_channel_2d",
    sets: &[
        "--set",
        "simulate.end_time=1.5",
        "--set",
        "simulate.checkpoint.every_time=0.1",
        "--set",
        "output.frame_interval=0.02",
    ],
};

/// A floating box (issue #6) released above its equilibrium, to t = 0.6 s (60 steps, ~4 s on
/// one thread): the rigid body moves across every checkpoint (every 0.05 s), frames every
/// 0.02 s with the body's surface.
const FLOATING: Scene = Scene {
    case: "floating_box_2d",
    sets: &[
        "--set",
        "resolution.d0=0.02",
        "--set",
        "simulate.end_time=0.6",
        "--set",
        "simulate.checkpoint.every_time=0.05",
        "--set",
        "output.frame_interval=0.02",
    ],
};

/// The sinking box (issue #6) to t = 0.5 s (~75 steps): the water under it is squeezed out at
/// 0.218 s and it lands on its `ground` at 0.308 s, after the checkpoints of 0.05 s and more.
const SINKING: Scene = Scene {
    case: "sinking_box_2d",
    sets: &[
        "--set",
        "resolution.d0=0.02",
        "--set",
        "simulate.end_time=0.5",
        "--set",
        "simulate.checkpoint.every_time=0.05",
        "--set",
        "output.frame_interval=0.05",
    ],
};

/// The PMS girder dropped onto two piers (issue #6) to t = 0.6 s: its `contact` support's touch
/// points, found from the pose each step (not saved), carry it from 0.34 s.
const PIERS: Scene = Scene {
    case: "girder_pier_drop_2d",
    sets: &[
        "--set",
        "simulate.end_time=0.6",
        "--set",
        "simulate.checkpoint.every_time=0.05",
        "--set",
        "output.frame_interval=0.05",
    ],
};

const SETS: &[&str] = DAM.sets;

impl Scene {
    fn file(&self) -> String {
        let file = format!("cases/{}.yaml", self.case);
        root().join(file).display().to_string()
    }

    fn command(&self, cwd: &Path, out: &str, extra: &[&str]) -> Command {
        let mut c = Command::new(exe());
        c.current_dir(cwd)
            .args(["-q", "simulate", &self.file(), "--out", out])
            .args(self.sets)
            .args(extra);
        if !extra.contains(&"--threads") {
            c.args(["--threads", "1"]);
        }
        c
    }

    fn stage(&self, base: &Path, out: &str) -> PathBuf {
        base.join(out).join(self.case).join("simulate")
    }
}

fn case() -> String {
    DAM.file()
}

fn command(cwd: &Path, out: &str, extra: &[&str]) -> Command {
    DAM.command(cwd, out, extra)
}

fn describe(o: &Output) -> String {
    format!(
        "status {:?}\n--- stdout\n{}--- stderr\n{}",
        o.status.code(),
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

fn run_ok(mut c: Command) -> Output {
    let o = c.output().expect("cannot start washout");
    assert_eq!(o.status.code(), Some(0), "{}", describe(&o));
    o
}

fn stage(base: &Path, out: &str) -> PathBuf {
    DAM.stage(base, out)
}

/// The uninterrupted dam break, made once for all tests of this file.
fn reference() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| uninterrupted(&DAM, "restart-reference"))
}

fn uninterrupted(scene: &Scene, tag: &str) -> PathBuf {
    let dir = temp_dir(tag);
    run_ok(scene.command(&dir, "a", &[]));
    scene.stage(&dir, "a")
}

fn frames(dir: &Path) -> usize {
    fs::read_dir(dir).map_or(0, |d| {
        d.filter(|e| {
            let name = e.as_ref().unwrap().file_name();
            let name = name.to_string_lossy();
            name.starts_with("fluid_") && name.ends_with(".vtu")
        })
        .count()
    })
}

/// Start a run and return it once a checkpoint exists and two more frames were written after
/// it, so that the kill leaves frames and rows to roll back.
fn start_and_wait(cwd: &Path, out: &str, extra: &[&str]) -> Child {
    start_scene_and_wait(&DAM, cwd, out, extra)
}

fn start_scene_and_wait(scene: &Scene, cwd: &Path, out: &str, extra: &[&str]) -> Child {
    let dir = scene.stage(cwd, out);
    let mut child = scene
        .command(cwd, out, extra)
        .stderr(Stdio::piped())
        .spawn()
        .expect("cannot start washout");
    let t0 = Instant::now();
    let mut seen: Option<usize> = None;
    loop {
        assert!(t0.elapsed() < Duration::from_secs(60), "no checkpoint");
        if seen.is_none() && dir.join("checkpoint.bin").is_file() {
            seen = Some(frames(&dir));
        }
        if seen.is_some_and(|n| frames(&dir) >= n + 2) {
            break;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    assert!(
        child.try_wait().unwrap().is_none(),
        "the run finished before it could be interrupted; make it longer"
    );
    child
}

fn compared_files(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| !n.starts_with("checkpoint") && n != "stage.json")
        .collect();
    names.sort();
    names
}

/// Every output of `b` is the one of the uninterrupted dam break.
fn assert_same_outputs(b: &Path) {
    assert_same_as(reference(), b);
}

/// Every output of `b` is the one of the uninterrupted run in `a`.
fn assert_same_as(a: &Path, b: &Path) {
    let names = compared_files(a);
    assert!(names.len() > 20, "{names:?}");
    assert_eq!(names, compared_files(b), "different sets of files");
    for name in &names {
        if name == "solver.csv" {
            assert_eq!(
                solver_without_wall_times(&a.join(name)),
                solver_without_wall_times(&b.join(name)),
                "solver.csv differs"
            );
        } else {
            assert!(
                fs::read(a.join(name)).unwrap() == fs::read(b.join(name)).unwrap(),
                "{name} differs from the uninterrupted run"
            );
        }
    }
    let json = fs::read_to_string(b.join("stage.json")).unwrap();
    assert!(json.contains("\"complete\": true"), "{json}");
}

#[test]
fn sigkill_then_resume_is_bitwise_identical() {
    reference();
    let dir = temp_dir("restart-kill");
    let mut child = start_and_wait(&dir, "b", &[]);
    child.kill().unwrap();
    child.wait().unwrap();
    let b = stage(&dir, "b");
    assert!(!b.join("stage.json").exists(), "killed run marked complete");
    let o = run_ok(command(&dir, "b", &["--resume"]));
    assert!(o.stdout.is_empty(), "-q prints nothing: {}", describe(&o));
    assert_same_outputs(&b);
}

/// Inflow and outflow across a checkpoint: the buffer's travelled distance, the counters and
/// the next particle id are restored, so the killed and resumed run makes and deletes the same
/// particles with the same ids, and flow.csv matches too.
#[test]
fn inflow_run_killed_and_resumed_is_bitwise_identical() {
    let a = uninterrupted(&INFLOW, "restart-inflow-reference");
    let flow = fs::read_to_string(a.join("flow.csv")).unwrap();
    let last: Vec<f64> = flow
        .lines()
        .last()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert!(
        last[2] > 0.0 && last[3] > 0.0,
        "no particle made or deleted: {flow}"
    );
    kill_resume_and_compare(&INFLOW, "restart-inflow", &a);
}

/// A moving rigid body across a checkpoint: its pose, momenta, accelerations (the coupling's
/// first guess) and support forces are restored, so bodies.csv, forces.csv and the body's
/// surface frames match the uninterrupted run byte for byte.
#[test]
fn moving_body_killed_and_resumed_is_bitwise_identical() {
    let a = uninterrupted(&FLOATING, "restart-floating-reference");
    let bodies = fs::read_to_string(a.join("bodies.csv")).unwrap();
    let z: Vec<f64> = bodies
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(2).unwrap().parse().unwrap())
        .collect();
    assert!(
        z[0] - z[z.len() - 1] > 0.02,
        "the box did not move: {:?}",
        (z[0], z[z.len() - 1])
    );
    kill_resume_and_compare(&FLOATING, "restart-floating", &a);
}

/// Water squeezed out from under a sinking box and a body landing on contact points across a
/// restart: the squeezed count (flow.csv), the deletion and the touches found after the resume
/// give the uninterrupted run's outputs byte for byte.
#[test]
fn squeezing_and_touching_bodies_killed_and_resumed_are_bitwise_identical() {
    for (scene, tag) in [(&SINKING, "restart-sinking"), (&PIERS, "restart-piers")] {
        let a = uninterrupted(scene, &format!("{tag}-reference"));
        // What each run must have done by its end: squeezed water, and be resting on its support.
        let done: &[(&str, &str)] = match scene.case {
            "sinking_box_2d" => &[("flow.csv", "squeezed"), ("bodies.csv", "box_floor_holds")],
            _ => &[("bodies.csv", "girder_piers_holds")],
        };
        for (file, col) in done {
            let csv = fs::read_to_string(a.join(file)).unwrap();
            let mut lines = csv.lines();
            let k = lines
                .next()
                .unwrap()
                .split(',')
                .position(|c| c == *col)
                .unwrap_or_else(|| panic!("{tag}: no column {col} in {file}"));
            let last: f64 = lines
                .last()
                .unwrap()
                .split(',')
                .nth(k)
                .unwrap()
                .parse()
                .unwrap();
            assert!(last > 0.0, "{tag}: {file} {col} is {last} at the end");
        }
        kill_resume_and_compare(scene, tag, &a);
    }
}

/// Kills a run of `scene` after a checkpoint, resumes it, and compares every output with the
/// uninterrupted run in `a`.
fn kill_resume_and_compare(scene: &Scene, tag: &str, a: &Path) {
    let dir = temp_dir(tag);
    let mut child = start_scene_and_wait(scene, &dir, "b", &[]);
    child.kill().unwrap();
    child.wait().unwrap();
    run_ok(scene.command(&dir, "b", &["--resume"]));
    assert_same_as(a, &scene.stage(&dir, "b"));
}

#[test]
fn sigint_writes_a_checkpoint_and_the_printed_command_resumes() {
    reference();
    let dir = temp_dir("restart-sigint");
    let child = start_and_wait(&dir, "b", &[]);
    // SAFETY: kill(2) on our own child's pid.
    assert_eq!(unsafe { libc::kill(child.id() as i32, libc::SIGINT) }, 0);
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(130), "{}", describe(&o));
    let err = String::from_utf8_lossy(&o.stderr).trim_end().to_owned();
    assert!(err.starts_with("interrupted at t = "), "{err}");
    let (_, resume) = err.split_once("resume with: ").expect("resume command");
    assert!(resume.ends_with(" --resume"), "{resume}");
    let mut words = resume.split(' ');
    assert_eq!(words.next(), Some("washout"));
    let mut c = Command::new(exe());
    c.current_dir(&dir).args(words);
    run_ok(c);
    assert_same_outputs(&stage(&dir, "b"));
}

#[test]
fn sigterm_stops_like_sigint() {
    let dir = temp_dir("restart-sigterm");
    let child = start_and_wait(&dir, "b", &[]);
    let before = fs::metadata(stage(&dir, "b").join("checkpoint.bin"))
        .unwrap()
        .modified()
        .unwrap();
    // SAFETY: kill(2) on our own child's pid.
    assert_eq!(unsafe { libc::kill(child.id() as i32, libc::SIGTERM) }, 0);
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(130), "{}", describe(&o));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.starts_with("interrupted at t = "), "{err}");
    let after = fs::metadata(stage(&dir, "b").join("checkpoint.bin"))
        .unwrap()
        .modified()
        .unwrap();
    assert!(after > before, "no checkpoint written on SIGTERM");
}

/// Checkpoints by wall-clock time (every 0.12 s) instead of simulated time: when checkpoints are
/// written is not an input of the results, so the resume matches the reference as well.
#[test]
fn wall_clock_checkpoints_resume_identically() {
    reference();
    let dir = temp_dir("restart-wall");
    let wall = [
        "--set",
        "simulate.checkpoint.every_time=100",
        "--set",
        "simulate.checkpoint.every_wall_minutes=0.002",
    ];
    let mut child = start_and_wait(&dir, "b", &wall);
    child.kill().unwrap();
    child.wait().unwrap();
    let mut args = vec!["--resume"];
    args.extend(wall);
    run_ok(command(&dir, "b", &args));
    assert_same_outputs(&stage(&dir, "b"));
}

#[test]
fn run_after_a_kill_resumes_by_itself() {
    reference();
    let dir = temp_dir("restart-run");
    let mut child = start_and_wait(&dir, "b", &[]);
    child.kill().unwrap();
    child.wait().unwrap();
    fs::write(
        dir.join("pipeline.yaml"),
        format!("version: 1\ncase: {}\nstages: [simulate]\n", case()),
    )
    .unwrap();
    let mut c = Command::new(exe());
    c.current_dir(&dir)
        .args(["run", "pipeline.yaml", "--threads", "1", "--out", "b"])
        .args(SETS);
    let o = run_ok(c);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("resuming from "), "{text}");
    assert_same_outputs(&stage(&dir, "b"));
}

/// A copy of the reference stage folder under `out` in a fresh `dir`.
fn copy_reference(dir: &Path, out: &str) -> PathBuf {
    let to = stage(dir, out);
    fs::create_dir_all(&to).unwrap();
    for name in fs::read_dir(reference()).unwrap() {
        let name = name.unwrap().file_name();
        fs::copy(reference().join(&name), to.join(&name)).unwrap();
    }
    to
}

/// `--resume` on a damaged copy: exit 2, the one-line message, outputs untouched.
fn refused(tag: &str, damage: impl Fn(&Path), extra: &[&str]) -> String {
    let dir = temp_dir(tag);
    let b = copy_reference(&dir, "b");
    damage(&b);
    let forces = fs::read(b.join("forces.csv")).unwrap();
    let mut args = vec!["--resume"];
    args.extend(extra);
    let o = command(&dir, "b", &args).output().unwrap();
    assert_eq!(o.status.code(), Some(2), "{}", describe(&o));
    let err = String::from_utf8_lossy(&o.stderr).trim_end().to_owned();
    assert!(!err.contains('\n'), "{err}");
    assert_eq!(fs::read(b.join("forces.csv")).unwrap(), forces);
    err
}

fn only_newest(dir: &Path) {
    fs::remove_file(dir.join("checkpoint.prev.bin")).unwrap();
}

fn edit(path: &Path, f: impl Fn(&mut Vec<u8>)) {
    let mut bytes = fs::read(path).unwrap();
    f(&mut bytes);
    fs::write(path, bytes).unwrap();
}

#[test]
fn damaged_checkpoints_each_have_their_own_error() {
    let corrupt = refused(
        "restart-corrupt",
        |d| {
            only_newest(d);
            edit(&d.join("checkpoint.bin"), |b| {
                let n = b.len() / 2;
                b[n] ^= 0x01;
            });
        },
        &[],
    );
    assert!(
        corrupt.contains("checkpoint.bin: checksum mismatch"),
        "{corrupt}"
    );
    let truncated = refused(
        "restart-truncated",
        |d| {
            only_newest(d);
            edit(&d.join("checkpoint.bin"), |b| b.truncate(b.len() - 100));
        },
        &[],
    );
    assert!(
        truncated.contains("checkpoint.bin: truncated: the header declares"),
        "{truncated}"
    );
    let version = refused(
        "restart-version",
        |d| {
            only_newest(d);
            // The code version string follows magic (8), format version (4) and its length (8).
            edit(&d.join("checkpoint.bin"), |b| b[20] = b'9');
        },
        &[],
    );
    assert!(
        version.contains("checkpoint.bin: written by washout 9."),
        "{version}"
    );
    assert!(version.contains("rerun without --resume"), "{version}");
    let threads = refused("restart-threads", |_| {}, &["--threads", "2"]);
    assert!(threads.contains("resume with --threads 1"), "{threads}");
    let other = refused("restart-other", |_| {}, &["--set", "simulate.beta=0.5"]);
    assert!(other.contains("of other inputs"), "{other}");
    let none = refused(
        "restart-none",
        |d| {
            for slot in ["checkpoint.bin", "checkpoint.prev.bin"] {
                fs::remove_file(d.join(slot)).unwrap();
            }
        },
        &[],
    );
    assert!(
        none.contains("simulate/checkpoint.bin: not found: run without --resume"),
        "{none}"
    );
    let all = [corrupt, truncated, version, threads, other, none];
    for (i, a) in all.iter().enumerate() {
        for b in &all[i + 1..] {
            assert_ne!(a, b);
        }
    }
}

#[test]
fn a_corrupt_newest_checkpoint_falls_back_to_the_previous_one() {
    let dir = temp_dir("restart-fallback");
    let b = copy_reference(&dir, "b");
    edit(&b.join("checkpoint.bin"), |bytes| {
        let n = bytes.len() - 20;
        bytes[n] ^= 0x80;
    });
    let o = run_ok(command(&dir, "b", &["--resume"]));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("checkpoint.bin: checksum mismatch")
            && err.contains("using an older checkpoint"),
        "{err}"
    );
    assert_same_outputs(&b);
}

#[test]
fn a_full_disk_stops_with_a_clear_error_and_keeps_the_last_checkpoint() {
    // RLIMIT_FSIZE makes any write past 100 kB fail (EFBIG, as a full disk fails with ENOSPC,
    // and it binds root too): frames (~56 kB) fit, a checkpoint (~165 kB) does not.
    let dir = temp_dir("restart-full");
    let b = copy_reference(&dir, "b");
    let before = fs::read(b.join("checkpoint.bin")).unwrap();
    let mut c = command(&dir, "b", &["--resume"]);
    // SAFETY: only async-signal-safe calls between fork and exec.
    unsafe {
        c.pre_exec(|| {
            libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
            let lim = libc::rlimit {
                rlim_cur: 100_000,
                rlim_max: 100_000,
            };
            if libc::setrlimit(libc::RLIMIT_FSIZE, &lim) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            Ok(())
        });
    }
    // Resume from the previous checkpoint, so that the run must write a new one.
    fs::remove_file(b.join("checkpoint.bin")).unwrap();
    fs::rename(b.join("checkpoint.prev.bin"), b.join("checkpoint.bin")).unwrap();
    let prev = fs::read(b.join("checkpoint.bin")).unwrap();
    assert_ne!(prev, before);
    let o = c.output().unwrap();
    assert_eq!(o.status.code(), Some(4), "{}", describe(&o));
    let err = String::from_utf8_lossy(&o.stderr).trim_end().to_owned();
    assert!(
        err.starts_with("error: cannot write ")
            && err.contains("checkpoint.next.bin: File too large"),
        "{err}"
    );
    assert_eq!(fs::read(b.join("checkpoint.bin")).unwrap(), prev);
    assert!(!b.join("stage.json").exists());
    run_ok(command(&dir, "b", &["--resume"]));
    assert_same_outputs(&b);
}
