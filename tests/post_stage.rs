//! `washout post` on a synthetic simulate stage (tests/common/synthetic.rs): a known pulse plus
//! noise on adaptive steps in the per-body forces.csv layout. The summary recovers the known
//! peak and impulse, the design comparison uses the gauge's peak velocity, and the verdict is
//! the one of the clean forces.

mod common;

use common::synthetic::{self, pulse, FX_PEAK, FZ_PEAK, MY_PEAK, U_PEAK};
use std::collections::HashMap;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use std::process::Command;
use washout::io::parse_text_csv;
use washout::post::{verdict, Loads, Supports};

fn fixture() -> PathBuf {
    common::root().join("tests/data/config/good/post_girder_2d.yaml")
}

fn washout(out: &Path, args: &[&str]) -> std::process::Output {
    Command::new(common::exe())
        .args(args)
        .arg("--out")
        .arg(out)
        .current_dir(common::root())
        .output()
        .unwrap()
}

/// Rows of a text table keyed by the first `key` columns joined with '/'.
fn table(path: &Path, key: usize) -> HashMap<String, HashMap<String, String>> {
    let (h, rows) = parse_text_csv(&std::fs::read_to_string(path).unwrap()).unwrap();
    rows.into_iter()
        .map(|r| {
            let k = r[..key].join("/");
            (k, h.iter().cloned().zip(r).collect())
        })
        .collect()
}

fn num(row: &HashMap<String, String>, col: &str) -> f64 {
    row[col]
        .parse()
        .unwrap_or_else(|_| panic!("{col}: {:?}", row[col]))
}

#[test]
fn post_recovers_peak_impulse_and_verdict() {
    let out = common::temp_dir("post-stage");
    synthetic::write_simulate(&out, "post_girder_2d");
    let case = fixture();
    let o = washout(&out, &["post", case.to_str().unwrap()]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&o.stderr)
    );
    eprintln!("{stdout}");
    let dir = out.join("post_girder_2d/post");
    let summary = table(&dir.join("summary.csv"), 3);
    let fx = &summary["force/girder/Fx"];
    let impulse = 2.0 * FX_PEAK / PI;
    eprintln!(
        "post stage: girder Fx raw peak {} at {}, filtered {} at {}, impulse {} (clean {FX_PEAK} at 1 s, impulse {impulse:.3})",
        fx["raw_peak"], fx["raw_peak_time"], fx["filtered_peak"], fx["filtered_peak_time"], fx["impulse"]
    );
    // Noise ±60 N/m (σ 35): the raw peak is above the clean one; the 15 Hz filter leaves
    // σ ≈ 35 √(14/1000) ≈ 4 N/m, so the filtered peak is within 2 % (4σ) and its time within
    // 0.05 s (the flat top, as in post::forces' test); the noise integrates to ≈ 1 N·s of 509.
    assert!(num(fx, "raw_peak") > FX_PEAK + 20.0);
    assert!((num(fx, "filtered_peak") / FX_PEAK - 1.0).abs() < 0.02);
    assert!((num(fx, "filtered_peak_time") - 1.0).abs() < 0.05);
    assert!((num(fx, "impulse") / impulse - 1.0).abs() < 0.01);
    assert_eq!(fx["unit"], "N/m");
    let fz = &summary["force/girder/Fz"];
    assert!(
        (num(fz, "filtered_max") / FZ_PEAK - 1.0).abs() < 0.03,
        "{fz:?}"
    );
    // The tank is a second body; the parts (_p, _v, _s) are not bodies or components.
    assert!(summary.contains_key("force/tank/My"));
    assert!(!summary
        .keys()
        .any(|k| k.contains("_p") || k.contains("_s/")));
    // Gauges: the peak level and velocity at frame times (a sample at t = 1 s).
    let h = &summary["gauge/h_up/level"];
    assert!((num(h, "raw_peak") - 0.4).abs() < 1e-9, "{h:?}");
    let ux = &summary["gauge/u_up/ux"];
    assert!((num(ux, "raw_peak") - U_PEAK).abs() < 1e-9, "{ux:?}");

    // Filtered histories on the uniform grid.
    let (h, rows) = washout::io::read_csv(&dir.join("filtered_girder.csv")).unwrap();
    assert_eq!(h, ["t", "Fx", "Fz", "My"]);
    assert!(rows.len() > 3000);

    // Design comparison for the girder only (post.body), at the gauge's peak speed.
    let design = table(&dir.join("design.csv"), 2);
    assert_eq!(design.len(), 4, "{design:?}");
    let jra = &design["girder/JRA drag"];
    let u = num(jra, "speed");
    assert!((num(jra, "estimate") - 0.5 * 1000.0 * 1.7 * u * u * 0.05).abs() < 1e-9);
    let ratio = num(jra, "simulated_over_estimate");
    assert!((ratio - num(fx, "filtered_peak") / num(jra, "estimate")).abs() < 1e-12);
    eprintln!("post stage: design {design:?}");

    // The verdict on the filtered forces is the clean forces' verdict within 0.01 s.
    let supports = Supports {
        friction: 0.6,
        anchor_capacity: 100.0,
        weight: 2500.0 * 9.81 * 0.01,
        weight_arm: 0.1,
        centre_arm: 0.1,
        centre_height: 0.025,
    };
    let t = synthetic::times();
    let clean = |a: f64| t.iter().map(|&s| a * pulse(s)).collect::<Vec<f64>>();
    let (cx, cz, cm) = (clean(FX_PEAK), clean(FZ_PEAK), clean(MY_PEAK));
    let loads = Loads {
        t: &t,
        fx: &cx,
        fz: &cz,
        my: Some(&cm),
    };
    let expected = verdict(&supports, &loads).unwrap();
    let got = table(&dir.join("verdict.csv"), 2);
    assert_eq!(got.len(), 3, "{got:?}");
    for m in &expected {
        let row = &got[&format!("girder/{}", m.mode.name())];
        eprintln!(
            "post stage: verdict {row:?}, clean first below 1 {:?}",
            m.first_below_one
        );
        assert_eq!(row["verdict"], if m.fails() { "fails" } else { "holds" });
        if let Some(clean_time) = m.first_below_one {
            assert!((num(row, "first_below_one") - clean_time).abs() < 0.01);
        }
    }
    // Sliding and overturning fail (at 0.59 s and 0.71 s), uplift holds (150 < 245 N/m).
    assert_eq!(got["girder/sliding"]["verdict"], "fails");
    assert_eq!(got["girder/uplift"]["verdict"], "holds");

    // Unchanged inputs: `run`-style skipping is by hash; a second `post` is forced and the
    // same. A case without a post section, or without a simulate run, names what is missing.
    let again = washout(&out, &["-q", "post", case.to_str().unwrap()]);
    assert!(again.status.success());
    let plain = common::root().join("tests/data/config/good/dam_break_2d.yaml");
    let e = washout(&out, &["-q", "post", plain.to_str().unwrap()]);
    assert_eq!(e.status.code(), Some(2));
    let msg = String::from_utf8_lossy(&e.stderr);
    assert!(
        msg.contains("dam_break_2d.yaml: post: the post stage needs a post section"),
        "{msg}"
    );
    let empty = common::temp_dir("post-stage-empty");
    let e = washout(&empty, &["-q", "post", case.to_str().unwrap()]);
    assert_eq!(e.status.code(), Some(2));
    let msg = String::from_utf8_lossy(&e.stderr);
    assert!(
        msg.contains("simulate/stage.json: no complete simulate run here"),
        "{msg}"
    );
}
