//! `washout study` end to end on fast ladders: the dam break's surge front against Martin &
//! Moyce (cases/dam_break_2d/reference/surge_front.csv) and the still tank's bottom pressure
//! against hydrostatics. The table has a row per rung, the plot is a real PNG, convergence.csv
//! holds the three rungs' GCI (or "not applicable" with the values), and a rerun skips the rungs
//! that are complete with the same inputs and reruns only the one that is not. Sweeps of one
//! parameter (`--sweep`): study/sweep.rs.

mod common;
#[path = "study/sweep.rs"]
mod sweep;

use std::collections::HashMap;
use std::path::Path;
use std::process::{Command, Output};
use washout::io::{parse_text_csv, read_csv};

/// `washout --threads 1 --out OUT ARGS…` in the repository root.
fn run(out: &Path, args: &[&str]) -> Output {
    Command::new(common::exe())
        .args(["--threads", "1", "--out"])
        .arg(out)
        .args(args)
        .current_dir(common::root())
        .output()
        .unwrap()
}

/// [`run`], which must succeed.
fn washout(out: &Path, args: &[&str]) -> Output {
    let o = run(out, args);
    assert!(
        o.status.success(),
        "washout {args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

/// The rows of a text table as column → cell maps.
fn rows(path: &Path) -> Vec<HashMap<String, String>> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let (h, rows) = parse_text_csv(&text).unwrap();
    rows.into_iter()
        .map(|r| h.iter().cloned().zip(r).collect())
        .collect()
}

fn num(row: &HashMap<String, String>, col: &str) -> f64 {
    row[col]
        .parse()
        .unwrap_or_else(|_| panic!("{col}: {:?}", row[col]))
}

const DAM_BREAK: [&str; 8] = [
    "study",
    "cases/dam_break_2d.yaml",
    "--d0",
    "0.1,0.05,0.025",
    "--set",
    "simulate.end_time=0.2",
    "--target",
    "20%",
];
const D0: [f64; 3] = [0.1, 0.05, 0.025];

#[test]
fn dam_break_study_writes_table_plot_and_convergence_and_resumes() {
    let out = common::temp_dir("study-dam-break");
    let first = washout(&out, &DAM_BREAK);
    // 0.1, 0.05 and 0.025 divide the 1 m × 2 m column: no warning about missing water.
    let printed = String::from_utf8_lossy(&first.stdout);
    assert!(!printed.contains("does not divide"), "{printed}");
    let study = out.join("dam_break_2d/study");
    let table = rows(&study.join("study.csv"));
    assert_eq!(table.len(), 3, "{table:?}");
    let mut row_errors = Vec::new();
    for (row, d0) in table.iter().zip(D0) {
        assert_eq!(num(row, "d0"), d0);
        assert_eq!(row["parameter"], "resolution.d0");
        assert_eq!(num(row, "setting"), d0);
        assert_eq!(row["quantity"], "surge_front_mean");
        let e = num(row, "error");
        assert!(e > 0.0 && e < 0.5, "d0 = {d0}: front error {e}");
        // The value is the mean front (the furthest particle plus d0/2, a = 1 m) at the Martin
        // & Moyce times the run reaches (T = 0.41 and 0.84; the end is T = 0.2 s × √(2g) =
        // 0.886), linearly between the frames around each.
        let sim = study.join(format!("d0_{d0}/simulate"));
        let fronts: Vec<(f64, f64)> = washout::io::read_pvd(&sim.join("fluid.pvd"))
            .unwrap()
            .into_iter()
            .map(|(t, file)| {
                let cloud = washout::io::read_vtu(&sim.join(file)).unwrap();
                let x = cloud.points.iter().map(|p| p[0]).fold(f64::MIN, f64::max);
                (t * (2.0f64 * 9.81).sqrt(), x + 0.5 * d0)
            })
            .collect();
        let at = |t: f64| {
            let k = fronts.iter().position(|f| f.0 >= t).unwrap();
            let ((t0, x0), (t1, x1)) = (fronts[k - 1], fronts[k]);
            x0 + (x1 - x0) * (t - t0) / (t1 - t0)
        };
        let mean = 0.5 * (at(0.41) + at(0.84));
        assert!(
            (num(row, "value") - mean).abs() < 1e-12,
            "{row:?} vs {mean}"
        );
        row_errors.push(e);
    }
    eprintln!("front RMS errors against Martin & Moyce to T = 0.886: {row_errors:?}");
    let particles: Vec<f64> = table.iter().map(|r| num(r, "particles")).collect();
    assert!(particles[0] < particles[1] && particles[1] < particles[2]);
    assert!(table
        .iter()
        .all(|r| num(r, "wall_s") > 0.0 && num(r, "steps") > 0.0));

    let png = std::fs::read(study.join("study.png")).unwrap();
    let (w, h, _) = washout::report::plot::decode(&png).unwrap();
    assert!(
        w > 0 && h > 0 && png.len() > 10_000,
        "{w}×{h}, {} bytes",
        png.len()
    );

    let conv = rows(&study.join("convergence.csv"));
    assert_eq!(conv.len(), 1);
    let c = &conv[0];
    let values: Vec<f64> = (1..=3).map(|k| num(c, &format!("value_{k}"))).collect();
    assert_eq!(values, [2, 1, 0].map(|k| num(&table[k], "value")));
    let (e21, e32) = (values[1] - values[0], values[2] - values[1]);
    eprintln!(
        "mean front to t = 0.2 s: {values:?}, verdict {}",
        c["verdict"]
    );
    if e32 / e21 > 0.0 {
        let p = (e32 / e21).abs().ln() / 2f64.ln();
        assert!((num(c, "order") - p).abs() < 1e-9, "{c:?}");
        let gci = 1.25 * (e21 / values[0]).abs() / (2f64.powf(p) - 1.0);
        assert!((num(c, "gci_fine") - gci).abs() < 1e-9 * gci);
    } else {
        assert!(c["verdict"].starts_with("not applicable"), "{c:?}");
        assert!(c["order"].is_empty() && c["gci_fine"].is_empty());
    }
    let rec = rows(&study.join("recommendation.csv"));
    assert!(rec.iter().any(|r| r["request"] == "next_rung"));
    assert!(rec.iter().any(|r| r["request"] == "target_error"));

    // Resume: the middle rung was interrupted (no completion mark); only it runs again.
    let mark = |d0: f64| study.join(format!("d0_{d0}/simulate/stage.json"));
    let before: Vec<String> = D0
        .map(|d| std::fs::read_to_string(mark(d)).unwrap())
        .to_vec();
    std::fs::remove_file(mark(D0[1])).unwrap();
    let o = washout(&out, &DAM_BREAK);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert_eq!(stdout.matches("skipped").count(), 2, "{stdout}");
    let after: Vec<String> = D0
        .map(|d| std::fs::read_to_string(mark(d)).unwrap())
        .to_vec();
    assert_eq!(after[0], before[0]);
    assert_eq!(after[2], before[2]);
    assert!(after[1].contains("\"complete\": true"));
    // Same values (the run is deterministic at a fixed thread count).
    let again = rows(&study.join("study.csv"));
    for (a, b) in table.iter().zip(&again) {
        assert_eq!(a["value"], b["value"]);
    }
}

#[test]
fn still_tank_study_measures_the_bottom_pressure_against_hydrostatics() {
    let out = common::temp_dir("study-hydrostatic");
    washout(
        &out,
        &[
            "study",
            "cases/hydrostatic_2d.yaml",
            "--d0",
            "0.1,0.05,0.025",
            "--set",
            "simulate.end_time=0.3",
        ],
    );
    let study = out.join("hydrostatic_2d/study");
    let table = rows(&study.join("study.csv"));
    assert_eq!(table.len(), 3);
    for (row, d0) in table.iter().zip([0.1, 0.05, 0.025]) {
        assert_eq!(row["quantity"], "p_bottom_pressure");
        // The gauge's last value against ρ g (H − z), H = 1 m, z = 0.0125 m.
        let (h, g) = read_csv(&study.join(format!("d0_{d0}/simulate/gauges.csv"))).unwrap();
        let col = h.iter().position(|c| c == "p_bottom").unwrap();
        let p = g.last().unwrap()[col];
        let exact = 1000.0 * 9.81 * (1.0 - 0.0125);
        assert_eq!(num(row, "value"), p);
        assert!((num(row, "error") - ((p - exact) / exact).abs()).abs() < 1e-15);
    }
    let errors: Vec<f64> = table.iter().map(|r| num(r, "error")).collect();
    assert!(errors[2] < errors[0], "{errors:?}");
}

/// The report prints the study's GCI band beside the peak forces, and "not applicable" with the
/// values for a non-monotone quantity; a study appearing re-runs the report (its input hash
/// includes convergence.csv).
#[test]
fn the_report_prints_the_study_band_or_not_applicable() {
    let out = common::temp_dir("study-report");
    common::synthetic::write_simulate(&out, "post_girder_2d");
    let case = "tests/data/config/good/post_girder_2d.yaml";
    washout(&out, &["post", case]);
    washout(&out, &["report", case]);
    let md = out.join("post_girder_2d/report/report.md");
    assert!(!std::fs::read_to_string(&md)
        .unwrap()
        .contains("Grid convergence"));
    let study = out.join("post_girder_2d/study");
    let stage = |s: &str| out.join("post_girder_2d").join(s);
    let loaded = common::case("../tests/data/config/good/post_girder_2d.yaml", &[]);
    let hash = || {
        washout::stages::report::input_hash(&loaded, &stage("simulate"), &stage("post"), &study)
            .unwrap()
    };
    let without = hash();
    std::fs::create_dir_all(&study).unwrap();
    std::fs::write(
        study.join("convergence.csv"),
        "quantity,unit,d0_1,d0_2,d0_3,value_1,value_2,value_3,verdict,order,extrapolated,\
         relative_error_21,gci_fine,band_low,band_high\n\
         girder_peak_Fx,N/m,0.01,0.02,0.04,104.0,112.0,144.0,monotone,2.0,100.0,\
         0.07692307692307693,0.03205128205128205,100.66666666666667,107.33333333333333\n\
         girder_peak_Fz,N/m,0.01,0.02,0.04,50.0,60.0,50.0,not applicable (oscillatory),,,,,,\n",
    )
    .unwrap();
    assert_ne!(hash(), without, "the report's input hash ignores the study");
    washout(&out, &["report", case]);
    let text = std::fs::read_to_string(&md).unwrap();
    assert!(text.contains("Grid convergence"), "{text}");
    assert!(text.contains("100.7 to 107.3 (± 3.205 %, p = 2)"), "{text}");
    assert!(
        text.contains("not applicable (oscillatory) (values 50, 60, 50)"),
        "{text}"
    );
}

/// Bad options and a case with nothing to measure are invalid input (exit 2), and the message
/// names the option or what the case would need.
#[test]
fn bad_ladders_and_cases_without_a_quantity_are_refused() {
    let out = common::temp_dir("study-refused");
    for (args, expect) in [
        (
            vec!["study", "cases/hydrostatic_2d.yaml", "--rungs", "2"],
            "at least three distinct spacings",
        ),
        (
            vec!["study", "cases/hydrostatic_2d.yaml", "--ratio", "0.5"],
            "--ratio: expected a refinement ratio above 1",
        ),
        (
            vec!["study", "cases/hydrostatic_2d.yaml", "--target", "five"],
            "--target: expected a relative error like 5%",
        ),
        (
            vec!["study", "cases/hydrostatic_2d.yaml", "--budget", "soon"],
            "--budget: expected a wall time like 30m",
        ),
        (
            vec!["study", "cases/poiseuille_2d.yaml"],
            "nothing to measure: a study needs post.body",
        ),
    ] {
        let o = run(&out, &args);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(expect), "{args:?}: {stderr}");
    }
    assert!(
        !out.join("hydrostatic_2d").exists(),
        "a refused study ran a rung"
    );
}
