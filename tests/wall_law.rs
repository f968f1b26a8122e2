//! The log-law wall function (`simulate.wall_model: log_law`, isph::wall_law) on the periodic
//! channel of poiseuille_2d (plates 1 m apart, 0.3 m period) filled with water (ν = 10⁻⁶).
//!
//! A log-law profile u(y) = u_τ/κ ln(E y u_τ/ν) laid on the particles must load each plate
//! with the wall shear ρ (1 − β) u_τ² per unit area: every marker reads the profile's u_τ
//! (isph::wall_law), and the pairs' sum is the unit shear of a linear profile by the lattice's
//! reflection symmetry, to the Morris operator's own accuracy: its regularisation
//! r·∇W/(r² + 0.01h²) lowers the nearest pairs (r = d₀, h = 1.5 d₀) by 2.2 %. Measured −2.1 %
//! (β = 0) and −2.2 / −2.4 % (β = 0.8, where the fluid's ν on the slip part adds its own) at
//! both spacings; 3 % is the tolerance.

mod common;

use washout::isph::wall_law::{E_SMOOTH, KAPPA};
use washout::simulation::Simulation;

const NU: f64 = 1e-6;
const RHO: f64 = 1000.0;
const PERIOD: f64 = 0.3;
const U_TAU: f64 = 0.05;

fn channel(sets: &[&str]) -> Simulation<2> {
    let mut all = vec![
        "fluid.viscosity=1e-6",
        "simulate.turbulence=sps",
        "simulate.wall_model=log_law",
    ];
    all.extend_from_slice(sets);
    Simulation::<2>::new(&common::case("poiseuille_2d.yaml", &all)).unwrap()
}

/// The viscous load along x on each plate per unit area under a log-law profile.
fn plate_shear(beta: f64, d0: f64) -> [f64; 2] {
    let mut sim = channel(&[
        &format!("simulate.beta={beta}"),
        &format!("resolution.d0={d0}"),
    ]);
    let f = &mut sim.state.fluid;
    for i in 0..f.len() {
        let z = f.pos[i][1];
        let y = z.min(1.0 - z);
        f.vel[i][0] = U_TAU / KAPPA * (E_SMOOTH * y * U_TAU / NU).ln();
    }
    let forces = sim.body_forces();
    [0, 1].map(|k| forces[k].pair.viscous[0] / PERIOD)
}

#[test]
fn a_log_law_profile_loads_each_plate_with_its_wall_shear() {
    for d0 in [1.0 / 30.0, 1.0 / 60.0] {
        for beta in [0.0, 0.8] {
            let expected = RHO * (1.0 - beta) * U_TAU * U_TAU;
            for tau in plate_shear(beta, d0) {
                let err = tau / expected - 1.0;
                assert!(
                    err.abs() < 0.03,
                    "d0 {d0}, beta {beta}: {tau} Pa against {expected} Pa ({:+.2} %)",
                    100.0 * err
                );
            }
        }
    }
}

/// The mean probe velocity u_x over 0.5 ≤ t ≤ 0.7 s of the girder case's bore (VALIDATION.md,
/// "β study") with the wall law.
fn bore_probe(beta: f64, d0: f64) -> f64 {
    let case = common::case(
        "bore_girder_rect_2d.yaml",
        &[
            &format!("simulate.beta={beta}"),
            &format!("resolution.d0={d0}"),
            "simulate.wall_model=log_law",
            "simulate.end_time=0.7",
        ],
    );
    let probe = common::gauge(&case, "probe");
    let mut sim = Simulation::<2>::new(&case).unwrap();
    let (mut sum, mut n) = (0.0, 0);
    while sim.state.time < 0.7 {
        sim.step().unwrap_or_else(|e| panic!("{e}"));
        if sim.state.time >= 0.5 {
            sum += sim.gauge(&probe)[0];
            n += 1;
        }
    }
    sum / n as f64
}

/// With the wall law the no-slip bed's effect on the bore is the flow's, not the spacing's:
/// the probe's u(β=1)/u(β=0) at d₀ = 0.02 and 0.01 agree within 2 % (the β = 1 mean itself
/// moves 2 % between them: 2.255 and 2.303 m/s). Without it the ratio is 1.38 and 1.42 there
/// and 1.035 at 0.0025 (the no-slip layer of the SPS viscosity C_s² d₀ U thins with d₀).
/// Measured 1.020 and 1.029; the bed still slows the bore (ratio > 1).
#[test]
fn the_bores_no_slip_slowdown_does_not_depend_on_the_spacing() {
    let ratio = |d0: f64| bore_probe(1.0, d0) / bore_probe(0.0, d0);
    let (coarse, fine) = (ratio(0.02), ratio(0.01));
    eprintln!("u(1)/u(0): {coarse:.4} at d0 0.02, {fine:.4} at 0.01");
    assert!(coarse > 1.0 && fine > 1.0, "{coarse} {fine}");
    assert!(
        (coarse / fine - 1.0).abs() < 0.02,
        "{coarse} against {fine}"
    );
}
