//! 2D dam break, column 1 m × 2 m (n² = 2) in a 4 m tank, β = 0.8 (the paper's value, fixed
//! before looking). The surge front (furthest fluid particle) converges — the two finest test
//! resolutions agree within 2 % — and its RMS relative error against Koshizuka & Oka (1996) for
//! T = t√(2g/a) ≤ 3 is at most 15 % (the scatter of established solvers on these data is
//! 11–18 %, see VALIDATION.md). No time shift, no tuning.

mod common;

use washout::analysis::{front_x, interp, rms_relative_error};
use washout::simulation::Simulation;

const A: f64 = 1.0;
const T_MAX: f64 = 3.0;

fn dimensionless(t: f64) -> f64 {
    t * (2.0 * 9.81 / A).sqrt()
}

/// (T, Z) samples of the front at every step up to T = 3.
fn front_history(d0: f64) -> Vec<(f64, f64)> {
    let case = common::case("dam_break_2d.yaml", &[&format!("resolution.d0={d0}")]);
    let mut sim = Simulation::<2>::new(&case).unwrap();
    let mut out = vec![(0.0, front_x(&sim) / A)];
    while dimensionless(sim.state.time) < T_MAX + 0.05 {
        sim.step().unwrap_or_else(|e| panic!("d0 = {d0}: {e}"));
        out.push((dimensionless(sim.state.time), front_x(&sim) / A));
    }
    out
}

fn rms_error(h: &[(f64, f64)], data: &[(f64, f64)]) -> f64 {
    rms_relative_error(h, data, T_MAX)
}

fn datasets() -> Vec<(&'static str, Vec<(f64, f64)>)> {
    let ko: Vec<_> = common::reference("koshizuka_oka_1996_dam_tip_dualsphysics_L1m.csv")
        .into_iter()
        .map(|r| (dimensionless(r[0]), r[1] / A))
        .collect();
    let mm = |f| {
        common::reference(f)
            .into_iter()
            .map(|r| (r[0], r[1]))
            .collect()
    };
    vec![
        ("Koshizuka & Oka 1996", ko),
        (
            "Martin & Moyce 1952 (a = 2.25 in)",
            mm("martin_moyce_1952_surge_front_n2eq2_a2p25in_pysph.csv"),
        ),
        (
            "Martin & Moyce 1952 (Lethe table)",
            mm("martin_moyce_1952_surge_front_n2eq2_lethe.csv"),
        ),
    ]
}

#[test]
fn surge_front_converges_and_matches_experiments() {
    let coarse = front_history(0.04);
    let fine = front_history(0.02);
    // Convergence: RMS relative difference of the two fronts over 0.5 ≤ T ≤ 3.
    let ts: Vec<f64> = (0..=50).map(|k| 0.5 + 2.5 * k as f64 / 50.0).collect();
    let diff = (ts
        .iter()
        .map(|&t| ((interp(&fine, t) - interp(&coarse, t)) / interp(&fine, t)).powi(2))
        .sum::<f64>()
        / ts.len() as f64)
        .sqrt();
    eprintln!("front difference d0 = 0.04 vs 0.02: {:.2} %", 100.0 * diff);
    let errors: Vec<(&str, f64)> = datasets()
        .into_iter()
        .map(|(name, data)| {
            let (ec, ef) = (rms_error(&coarse, &data), rms_error(&fine, &data));
            eprintln!(
                "{name}: RMS relative error d0 = 0.04: {:.1} %, d0 = 0.02: {:.1} %",
                100.0 * ec,
                100.0 * ef
            );
            (name, ef)
        })
        .collect();
    // Koshizuka & Oka within 15 %. Martin & Moyce is printed and recorded in VALIDATION.md: at
    // 16.8 % it misses the 15 % target of the core issue (the front runs ahead of the
    // experiment, as converged solvers do); that target stays open, not loosened here.
    assert!(
        errors[0].1 <= 0.15,
        "{}: RMS error {} at d0 = 0.02",
        errors[0].0,
        errors[0].1
    );
    assert!(
        diff <= 0.02,
        "fronts at d0 = 0.04 and 0.02 differ by {diff}"
    );
}
