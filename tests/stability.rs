//! Stability at the extremes of Δt (issue 8), on the dam break at d₀ = 0.04 (h = 0.06 m) to
//! t = 0.75 s, through the impact on the far wall and the splash up it (11.7–14.3 m/s; the
//! case file ends at 0.68 s, the validation window; past it the splash leaves the domain's
//! top at 0.99 s). Ended at 0.68 s, the 2× fixed Δt reached its stop at its last step or not
//! at all, a knife-edge that the wall-contact change of 2026-12-17 tipped. The CFL limit of
//! the issue is the adaptive Δt's, 0.25 h/U with U = √(2 g H) = 6.26 m/s, the column's free-fall speed: 2.4 ms.
//! - Adaptive Δt at 1×, 2×, 4× and 5× that limit (`cfl` 0.25, 0.5, 1 and 1.25) must finish:
//!   from 4× on the force limit on the whole acceleration holds the impact.
//! - A fixed Δt at 1× finishes; at 3× and 5× the run must stop with a message that names
//!   `simulate.time_step.fixed`, before a step whose Courant number Δt·U_max/h exceeds 1, the
//!   value where the measured runs broke (`FIXED_DT_COURANT_BREAK`, VALIDATION.md). At 2× the
//!   splash's speed decides which: 11.7–14.3 m/s puts its Courant number at 0.93–1.14, and the
//!   side it falls on flipped with each of the last two changes of the wall physics (stopped
//!   until 2026-12-24, finished with the density term beside fixed walls, stopped at 1.14 since
//!   the impact term acts on the first wall layer only, 2026-12-25). So at 2× the test holds
//!   what the issue asks of a fixed Δt beyond the limit on either side: no step above Courant 1
//!   is taken, and the run either finishes or is stopped with that message. This checks the
//!   guard at 2×, not the splash's physics (the finished branch's Courant bound holds whenever
//!   the guard works); 3× and 5× are where it must act.
//!
//! Every run's tables must hold finite numbers only, and its frames stay readable.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use washout::io::{read_csv, read_pvd, read_vtu};

const LIMIT: f64 = 0.0024;
/// The smoothing length at d₀ = 0.04 (h/d₀ = 1.5) [m].
const H: f64 = 0.06;

struct Run {
    out: Output,
    stage: PathBuf,
}

fn dam_break(tag: &str, set: &str) -> Run {
    let dir = common::temp_dir(tag);
    let out = Command::new(common::exe())
        .arg("--out")
        .arg(&dir)
        .args(["-q", "simulate"])
        .arg(common::root().join("cases/dam_break_2d.yaml"))
        .args([
            "--set",
            "resolution.d0=0.04",
            "--set",
            "simulate.end_time=0.75",
        ])
        .args(["--set", set])
        .output()
        .unwrap();
    Run {
        out,
        stage: dir.join("dam_break_2d/simulate"),
    }
}

fn stderr(run: &Run) -> String {
    String::from_utf8_lossy(&run.out.stderr).into_owned()
}

/// The solver.csv rows (all finite), and every listed frame readable.
fn checked_rows(run: &Run) -> (Vec<String>, Vec<Vec<f64>>) {
    let (header, rows) = read_csv(&run.stage.join("solver.csv")).unwrap();
    assert!(
        rows.iter().flatten().all(|v| v.is_finite()),
        "a non-finite value in {}",
        run.stage.join("solver.csv").display()
    );
    for table in ["gauges.csv", "forces.csv"] {
        let (_, r) = read_csv(&run.stage.join(table)).unwrap();
        assert!(r.iter().flatten().all(|v| v.is_finite()), "{table}");
    }
    for (_, file) in read_pvd(&run.stage.join("fluid.pvd")).unwrap() {
        read_vtu(&run.stage.join(file)).unwrap();
    }
    (header, rows)
}

/// The run's solver.csv (header, rows), all finite, after it finished.
fn finishes(run: &Run) -> (Vec<String>, Vec<Vec<f64>>) {
    assert!(run.out.status.success(), "{}", stderr(run));
    let (header, rows) = checked_rows(run);
    let t = common::column(&header, &rows, "t");
    assert!(*t.last().unwrap() >= 0.75 - 1e-9);
    (header, rows)
}

/// Exit 3 with `event`, and the Courant number Δt·U_max/h of every step taken.
fn stops(run: &Run, event: &str) -> (String, Vec<f64>) {
    let msg = stderr(run);
    assert_eq!(run.out.status.code(), Some(3), "{msg}");
    assert!(msg.contains(&format!("error: {event} at step")), "{msg}");
    assert!(
        !run.stage.join("stage.json").exists(),
        "a stopped stage is not complete"
    );
    let (header, rows) = checked_rows(run);
    (msg, courant_numbers(&header, &rows))
}

/// The Courant number Δt·U_max/h of every step in solver.csv's rows.
fn courant_numbers(header: &[String], rows: &[Vec<f64>]) -> Vec<f64> {
    let (dt, u) = (
        common::column(header, rows, "dt"),
        common::column(header, rows, "u_max"),
    );
    dt.iter().zip(&u).map(|(dt, u)| dt * u / H).collect()
}

fn stopped_by_the_courant_limit(run: &Run, dt: f64) {
    let (msg, courant) = stops(run, "stopped before a blow-up");
    assert!(msg.contains("time step"), "{msg}");
    assert!(msg.contains("simulate.time_step.fixed"), "{msg}");
    assert!(msg.contains(&format!("fixed Δt {dt:.3e} s")), "{msg}");
    // Stopped after the step whose end velocity would put the next step above the limit: that
    // step's row is not written (solver.csv holds the steps before it), all of which were
    // within the limit.
    let stated: f64 = msg
        .split("Δt·U_max/h = ")
        .nth(1)
        .and_then(|r| r.split_whitespace().next())
        .and_then(|c| c.parse().ok())
        .unwrap_or_else(|| panic!("no Courant number in {msg}"));
    assert!(stated > 1.0, "{msg}");
    assert!(courant.iter().all(|&c| c <= 1.0), "{courant:?}");
}

fn out_dir(run: &Run) -> &Path {
    run.stage.parent().unwrap().parent().unwrap()
}

#[test]
fn adaptive_time_step_holds_at_one_and_two_times_the_cfl_limit() {
    for (cfl, tag) in [(0.25, "stab-cfl1"), (0.5, "stab-cfl2")] {
        let run = dam_break(tag, &format!("simulate.time_step.cfl={cfl}"));
        let (_, rows) = finishes(&run);
        eprintln!("cfl = {cfl}: {} steps", rows.len());
        std::fs::remove_dir_all(out_dir(&run)).ok();
    }
}

/// At cfl = 1 and 1.25 (4× and 5×) the impact's pressure accelerates the splash faster than
/// the Courant limit follows: before the force limit took the whole acceleration (pressure
/// included, DESIGN §2) the 4× run blew up at the impact (t = 0.672 s, density error 0.63).
/// Now the force limit sets Δt there and both runs must finish, with at least one step taken
/// below the Courant limit of its own U_max.
#[test]
fn adaptive_time_step_at_four_and_five_times_the_cfl_limit_holds_through_the_impact() {
    for (cfl, tag) in [(1.0, "stab-cfl4"), (1.25, "stab-cfl5")] {
        let run = dam_break(tag, &format!("simulate.time_step.cfl={cfl}"));
        let (header, rows) = finishes(&run);
        let (limit, u) = (
            common::column(&header, &rows, "dt_limit"),
            common::column(&header, &rows, "u_max"),
        );
        let by_force = limit
            .iter()
            .zip(&u)
            .filter(|(dt, u)| **dt < 0.99 * cfl * H / **u)
            .count();
        eprintln!(
            "cfl = {cfl}: {} steps, {by_force} set by the force limit",
            rows.len()
        );
        assert!(by_force > 0);
        std::fs::remove_dir_all(out_dir(&run)).ok();
    }
}

#[test]
fn fixed_time_step_at_one_two_three_and_five_times_the_cfl_limit() {
    let run = dam_break("stab-fix1", &format!("simulate.time_step.fixed={LIMIT}"));
    finishes(&run);
    std::fs::remove_dir_all(out_dir(&run)).ok();
    let dt = 2.0 * LIMIT;
    let run = dam_break("stab-fix2", &format!("simulate.time_step.fixed={dt}"));
    if run.out.status.success() {
        let (header, rows) = finishes(&run);
        let largest = courant_numbers(&header, &rows)
            .into_iter()
            .fold(0.0, f64::max);
        eprintln!("fixed 2×: finished, largest step Courant number {largest:.3}");
        assert!(largest <= 1.0, "a step at Courant {largest} was taken");
    } else {
        stopped_by_the_courant_limit(&run, dt);
        eprintln!("fixed 2×: stopped before a step above Courant 1");
    }
    std::fs::remove_dir_all(out_dir(&run)).ok();
    for (k, tag) in [(3.0, "stab-fix3"), (5.0, "stab-fix5")] {
        let dt = k * LIMIT;
        let run = dam_break(tag, &format!("simulate.time_step.fixed={dt}"));
        stopped_by_the_courant_limit(&run, dt);
        std::fs::remove_dir_all(out_dir(&run)).ok();
    }
}
