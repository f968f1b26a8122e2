//! The paper's passively moving solid (PMS, §5.1; coupling::pms) against Archimedes and
//! against Qiu et al.'s (2017) experiments: a floating box's draft, a falling and a floating
//! solid's height against time.

mod common;

use washout::config::model::GaugeKind;
use washout::simulation::Simulation;

/// The experiment's curve of cases/<case>/reference/<file>: (t, height of the centre).
fn experiment(case: &str, file: &str) -> Vec<(f64, f64)> {
    common::case_reference(case, file)
        .into_iter()
        .map(|v| (v[0], v[1]))
        .collect()
}

/// Runs a case with one body to its end: (t, centre height) from t = 0.
fn track(case: &washout::config::model::Case) -> Vec<(f64, f64)> {
    let mut sim = Simulation::<2>::new(case).unwrap();
    let mut track = vec![(0.0, sim.state.bodies[0].body.position[1])];
    while sim.state.time < case.simulate.end_time {
        sim.step().unwrap_or_else(|e| panic!("{}: {e}", case.name));
        track.push((sim.state.time, sim.state.bodies[0].body.position[1]));
    }
    track
}

/// The RMS difference between the simulated and the measured height at the experiment's
/// times, over the measured travel (max − min).
fn rms_over_travel(track: &[(f64, f64)], exp: &[(f64, f64)]) -> f64 {
    let end = track.last().unwrap().0;
    let used: Vec<_> = exp.iter().filter(|e| e.0 >= 0.0 && e.0 <= end).collect();
    let sum: f64 = used
        .iter()
        .map(|e| (common::interp(track, e.0) - e.1).powi(2))
        .sum();
    let rms = (sum / used.len() as f64).sqrt();
    let (lo, hi) = exp.iter().fold((f64::MAX, f64::MIN), |(lo, hi), e| {
        (lo.min(e.1), hi.max(e.1))
    });
    eprintln!(
        "{} experimental points to t = {end:.3} s: RMS {rms:.5} m over a travel of {:.4} m",
        used.len(),
        hi - lo
    );
    rms / (hi - lo)
}

/// A 0.4 × 0.2 m box of 500 kg/m³ released 0.05 m above its floating position, as a PMS body
/// at d₀ = 0.02 (10 particles tall): the draft, measured from the simulated free surface at
/// the level gauges 0.1 m off the box's sides and averaged over the whole heave periods of
/// t = 2–8 s, is H/2 within 2 % (the criterion: Archimedes, ρ_s/ρ_w H), and the box
/// floats upright: it rocks with the tank's sloshing (up to 0.021 rad by t = 8 s; the
/// force-based coupling on the same case 0.015 rad), far from capsizing; the bound is 3°.
/// Measured 2026-12-17: −0.57 % with the force limit on the whole acceleration (−1.0 %
/// before); −0.47 % since the interior's expansion is relaxed (2026-12-24), −0.68 % since
/// the expansion beside wet fixed walls is corrected too (2026-12-24, later), −0.83 % since
/// the impact term acts on the first wall layer only (2026-12-25); at d₀ = 0.01
/// −0.25 % PMS and +1.4 % force-based (VALIDATION.md).
#[test]
fn pms_floating_box_floats_at_its_archimedes_draft() {
    let case = common::case(
        "floating_box_2d.yaml",
        &[
            "resolution.d0=0.02",
            "walls[1].body.coupling=pms",
            "simulate.end_time=8",
        ],
    );
    let gauges: Vec<_> = case
        .output
        .gauges
        .iter()
        .filter(|g| g.kind == GaugeKind::Level && g.name.starts_with("level_box"))
        .collect();
    assert_eq!(gauges.len(), 2);
    let height = 0.2;
    let mut sim = Simulation::<2>::new(&case).unwrap();
    // (t, centre z, draft from the side gauges)
    let mut samples = Vec::new();
    let mut tilt: f64 = 0.0;
    while sim.state.time < case.simulate.end_time {
        sim.step().unwrap_or_else(|e| panic!("{e}"));
        let body = &sim.state.bodies[0].body;
        tilt = tilt.max(body.angle().abs());
        if sim.state.time >= 2.0 {
            let level = gauges.iter().map(|g| sim.gauge(g)[0]).sum::<f64>() / 2.0;
            let z = body.position[1];
            samples.push((sim.state.time, z, level - (z - 0.5 * height)));
        }
    }
    let mean_z = samples.iter().map(|s| s.1).sum::<f64>() / samples.len() as f64;
    let up: Vec<usize> = (1..samples.len())
        .filter(|&k| samples[k - 1].1 < mean_z && samples[k].1 >= mean_z)
        .collect();
    assert!(up.len() >= 3, "fewer than two whole periods: {up:?}");
    let whole = &samples[up[0]..*up.last().unwrap()];
    let draft = whole.iter().map(|s| s.2).sum::<f64>() / whole.len() as f64;
    let expected = 500.0 / case.fluid.density * height;
    eprintln!(
        "draft {draft:.5} m over {} periods ({:.2} to {:.2} s) against {expected} m: {:+.2} %; \
         largest tilt {tilt:.1e} rad",
        up.len() - 1,
        whole[0].0,
        whole.last().unwrap().0,
        100.0 * (draft / expected - 1.0)
    );
    assert!((draft / expected - 1.0).abs() < 0.02, "draft {draft}");
    assert!(tilt < 3f64.to_radians(), "tilt {tilt} rad");
}

/// Qiu et al.'s falling solid (cases/qiu_falling_2d.yaml, PMS, d₀ = 0.002: 10 particles
/// across): the centre's height against the experiment's within an RMS of 10 % of its travel
/// (the criterion). Measured 2026-12-17: 8.5 %; 9.3 % since the density term relaxes
/// the interior's expansion (2026-12-24); the square falls about 0.02 s ahead of
/// the experiment, and rests 4.5 mm lower, where the experiment's curve ends at 0.0145 m for
/// a centre that lies 0.010 m over the floor (VALIDATION.md).
#[test]
fn qiu_falling_solid_follows_the_experiment() {
    let case = common::case("qiu_falling_2d.yaml", &[]);
    let exp = experiment(
        "qiu_falling_2d",
        "qiu_2017_falling_solid_in_water_vertical_position.csv",
    );
    let error = rms_over_travel(&track(&case), &exp);
    assert!(error < 0.10, "RMS {:.1} % of the travel", 100.0 * error);
}
