//! A plane jet on a plate (cases/jet_on_plate_2d.yaml, g = 0): h = 0.1 m at U = 2 m/s turned
//! through 90° both ways by the plate, whose steady load is ρU²h = 400 N/m by the momentum
//! theorem. At d₀ = 0.01 (10 particles across the jet), from t = 0.5 s (the first impact's
//! splash gone by) to 1.0 s:
//! - the jet brings ρU²h (its momentum flux over a reach upstream, within 2 %) and the water's
//!   x-momentum is steady (its rate of change within 1 % of ρU²h): so the water loses ρU²h a
//!   second, and the plate, its only boundary, is what takes it. That the scheme's own pairs
//!   hand all of it to the plate (rather than some to the kernel-corrected gradient's
//!   non-antisymmetric fluid pairs) is not shown by this balance;
//! - the two evaluations of the load on the plate (pair forces, surface integral) are within
//!   10 % of that loss: the accuracy a reported load needs for issue 5's 15 % against a
//!   measured force, with the experiments' own ~5 % scatter left over. Measured: −3.6 % and
//!   −4.6 %; with the impact term on the deeper wall layers' markers (before 2026-12-25,
//!   boundary::marker) −12 % and −15 %, which this bound catches. At 5 and 20 particles across
//!   (documented runs) the loads lie within −14…+7 % (VALIDATION.md): not a converged result.

mod common;

use washout::simulation::Simulation;

const RHO: f64 = 1000.0;
const U: f64 = 2.0;
const H: f64 = 0.1;
const T0: f64 = 0.5;
const T1: f64 = 1.0;
/// The jet's reach where its momentum flux is read: between the buffer (x ≤ 0.2 m) and the
/// plate's stagnation region (x ≥ 0.85 m), within the jet's band (z 0.45–0.55 m; the splash
/// of the first impact may cross the reach elsewhere).
const REACH: (f64, f64) = (0.4, 0.7);
const BAND: (f64, f64) = (0.4, 0.6);

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

#[test]
fn jet_load_on_a_plate_follows_the_momentum_theorem() {
    let case = common::case(
        "jet_on_plate_2d.yaml",
        &[&format!("simulate.end_time={T1}")],
    );
    let mut sim = Simulation::<2>::new(&case).unwrap();
    let (mut momentum, mut flux, mut pair, mut surface) = (vec![], vec![], vec![], vec![]);
    while sim.state.time < T1 - 1e-9 {
        sim.step().unwrap_or_else(|e| panic!("{e}"));
        if sim.state.time < T0 {
            continue;
        }
        let f = &sim.state.fluid;
        let m = sim.par.mass;
        momentum.push((sim.state.time, m * f.vel.iter().map(|v| v[0]).sum::<f64>()));
        let reach: f64 = (0..f.len())
            .filter(|&i| {
                let x = &f.pos[i];
                x[0] > REACH.0 && x[0] < REACH.1 && x[1] > BAND.0 && x[1] < BAND.1
            })
            .map(|i| m * f.vel[i][0] * f.vel[i][0])
            .sum();
        flux.push(reach / (REACH.1 - REACH.0));
        let load = &sim.body_forces()[0];
        pair.push(load.pair.pressure[0]);
        surface.push(load.surface[0]);
    }
    let exact = RHO * U * U * H;
    let (brought, change) = (mean(&flux), common::line_fit(&momentum).2);
    let felt = brought - change;
    let (fp, fs) = (mean(&pair), mean(&surface));
    eprintln!(
        "rho U^2 h = {exact} N/m; jet flux {brought:.1} ({:+.2} %), dP/dt {change:.2}: the water \
         loses {felt:.1} N/m; pair forces {fp:.1} ({:+.1} % of it), surface integral {fs:.1} \
         ({:+.1} %)",
        100.0 * (brought / exact - 1.0),
        100.0 * (fp / felt - 1.0),
        100.0 * (fs / felt - 1.0)
    );
    assert!((brought / exact - 1.0).abs() < 0.02, "jet flux {brought}");
    assert!(
        change.abs() < 0.01 * exact,
        "water's momentum changes at {change} N/m"
    );
    for (name, load) in [("pair forces", fp), ("surface integral", fs)] {
        assert!(
            (load / felt - 1.0).abs() < 0.10,
            "{name} {load} N/m against the {felt} N/m the water loses"
        );
    }
}
