//! `washout study --sweep PATH=v1,v2,…` on the coarse dam break (d0 = 0.1 m to t = 0.2 s): a
//! row per value with its parameter and setting, each value a stage in
//! `study/<PATH>_<value>/` that a rerun skips; a value that blows up is a row with its message
//! (and is not run again); a bad key or value is refused before anything runs.

use super::{common, num, rows, run, washout};
use std::path::Path;

const CASE: &str = "cases/dam_break_2d.yaml";

fn sweep(out: &Path, spec: &str) -> std::process::Output {
    washout(
        out,
        &[
            "study",
            CASE,
            "--d0",
            "0.1",
            "--set",
            "simulate.end_time=0.2",
            "--sweep",
            spec,
        ],
    )
}

#[test]
fn an_alpha_sweep_has_a_row_per_value_and_a_rerun_skips_the_finished_points() {
    let out = common::temp_dir("study-sweep-alpha");
    let first = sweep(&out, "simulate.alpha=0.5,0,0.1");
    let printed = String::from_utf8_lossy(&first.stdout);
    assert!(printed.contains("not applicable to a sweep"), "{printed}");
    let study = out.join("dam_break_2d/study");
    let table = rows(&study.join("sweep_simulate.alpha.csv"));
    assert_eq!(table.len(), 3, "{table:?}");
    let mut values = Vec::new();
    for (row, alpha) in table.iter().zip(["0", "0.1", "0.5"]) {
        assert_eq!(row["parameter"], "simulate.alpha");
        assert_eq!(row["setting"], alpha);
        assert_eq!(num(row, "d0"), 0.1);
        assert_eq!(row["quantity"], "surge_front_mean");
        assert_eq!(row["status"], "complete");
        assert!(num(row, "wall_s") > 0.0 && num(row, "steps") > 0.0);
        // The point's run used the value: solver.csv logs the relaxation α of every step.
        let sim = study.join(format!("simulate.alpha_{alpha}/simulate"));
        let (h, steps) = washout::io::read_csv(&sim.join("solver.csv")).unwrap();
        let a = h.iter().position(|c| c == "alpha").unwrap();
        let want: f64 = alpha.parse().unwrap();
        assert!(steps.iter().all(|s| s[a] == want), "alpha {alpha}");
        values.push(num(row, "value"));
    }
    eprintln!("mean front x/a at alpha 0, 0.1, 0.5: {values:?}");
    assert!(values[0] != values[2], "alpha changed nothing: {values:?}");
    let png = std::fs::read(study.join("sweep_simulate.alpha.png")).unwrap();
    assert!(washout::report::plot::decode(&png).is_ok() && png.len() > 10_000);
    // Grid convergence and the recommendation are the ladder's: a sweep writes neither.
    assert!(!study.join("convergence.csv").exists());
    assert!(!study.join("recommendation.csv").exists());

    let again = sweep(&out, "simulate.alpha=0,0.1,0.5");
    let stdout = String::from_utf8_lossy(&again.stdout);
    assert_eq!(stdout.matches("skipped").count(), 3, "{stdout}");
    let mark = study.join("simulate.alpha_0.1/simulate/stage.json");
    std::fs::remove_file(&mark).unwrap();
    let third = sweep(&out, "simulate.alpha=0,0.1,0.5");
    let stdout = String::from_utf8_lossy(&third.stdout);
    assert_eq!(stdout.matches("skipped").count(), 2, "{stdout}");
    assert!(std::fs::read_to_string(&mark)
        .unwrap()
        .contains("\"complete\": true"));
    let rerun = rows(&study.join("sweep_simulate.alpha.csv"));
    for (a, b) in table.iter().zip(&rerun) {
        assert_eq!(a["value"], b["value"]);
    }
}

/// A bound of 1e-9 on the density error stops the run at its second step (the first step's
/// error is round-off, 2e-15): the study goes on, its row says where and why, and a rerun
/// reports it from the point's blow_up.json without running it again.
#[test]
fn a_point_that_blows_up_is_a_row_with_its_message_and_is_not_rerun() {
    let out = common::temp_dir("study-sweep-blow-up");
    let spec = "simulate.blow_up.max_density_error=1e-9,0.5";
    let first = sweep(&out, spec);
    let study = out.join("dam_break_2d/study");
    let table = rows(&study.join("sweep_simulate.blow_up.max_density_error.csv"));
    assert_eq!(table.len(), 2, "{table:?}");
    let (blown, fine) = (&table[0], &table[1]);
    assert_eq!(blown["setting"], "1e-9");
    assert!(
        blown["status"].starts_with("blow-up at step") && blown["status"].contains("density"),
        "{blown:?}"
    );
    assert!(blown["quantity"].is_empty() && blown["value"].is_empty());
    // 200 fluid and 394 wall particles at d0 = 0.1, read from the frames it wrote.
    assert_eq!(num(blown, "particles"), 594.0);
    assert_eq!(fine["status"], "complete");
    assert_eq!(num(fine, "particles"), 594.0);
    let printed = String::from_utf8_lossy(&first.stdout);
    assert!(printed.contains("= 1e-9: blow-up at step"), "{printed}");
    assert!(study
        .join("simulate.blow_up.max_density_error_1e-9/blow_up.json")
        .is_file());

    let again = sweep(&out, spec);
    let stdout = String::from_utf8_lossy(&again.stdout);
    assert!(
        stdout.contains("blew up before with the same inputs, skipped"),
        "{stdout}"
    );
    assert_eq!(stdout.matches("skipped").count(), 2, "{stdout}");
    let rerun = rows(&study.join("sweep_simulate.blow_up.max_density_error.csv"));
    assert_eq!(rerun[0]["status"], blown["status"]);
}

/// A bad key, a value the case's range refuses, a value that is no number, a single value, a
/// sweep of the spacing and a sweep with the ladder's options are invalid input (exit 2), named
/// as the sweep, and nothing runs.
#[test]
fn bad_sweep_keys_and_values_are_refused_naming_the_key() {
    let out = common::temp_dir("study-sweep-refused");
    for (extra, expect) in [
        (
            vec!["--sweep", "simulate.alpa=0,0.1"],
            "--sweep simulate.alpa=0,0.1: simulate.alpa: unknown key; expected one of",
        ),
        (
            vec!["--sweep", "simulate.alpha=0,2"],
            "--sweep simulate.alpha=0,2: simulate.alpha: expected a number in [0, 1], got 2",
        ),
        (
            vec!["--sweep", "simulate.time_step.cfl=0.5,fast"],
            "simulate.time_step.cfl: expected a number in (0, 2], got \"fast\"",
        ),
        (
            vec!["--sweep", "resolution.kernel=wendland_c2,gauss"],
            "--sweep resolution.kernel=wendland_c2,gauss: resolution.kernel:",
        ),
        (
            vec!["--sweep", "simulate.alpha=0.1"],
            "a sweep needs at least two distinct values",
        ),
        (
            vec!["--sweep", "resolution.d0=0.1,0.05"],
            "give the spacings with --d0",
        ),
        (
            vec!["--sweep", "simulate.alpha=0,0.1", "--ratio", "2"],
            "a sweep runs at one spacing",
        ),
        (
            vec!["--sweep", "simulate.alpha=0,0.1", "--target", "5%"],
            "not applicable to a sweep of simulate.alpha",
        ),
    ] {
        let mut args = vec!["study", CASE];
        args.extend(&extra);
        let o = run(&out, &args);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {stderr}");
        assert!(stderr.contains(expect), "{extra:?}: {stderr}");
    }
    assert!(!out.join("dam_break_2d").exists(), "a refused sweep ran");
}
