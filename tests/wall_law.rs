//! The log-law wall function (`simulate.wall_model: log_law`, isph::wall_law) on the periodic
//! channel of poiseuille_2d (plates 1 m apart, 0.3 m period) filled with water (ν = 10⁻⁶).
//!
//! A log-law profile u(y) = u_τ/κ ln(E y u_τ/ν) laid on the particles must load each plate
//! with the wall shear ρ (1 − β) u_τ² per unit area: every marker reads the profile's u_τ
//! (isph::wall_law), and the pairs' sum is the unit shear of a linear profile by the lattice's
//! reflection symmetry, to the Morris operator's own accuracy: its regularisation
//! r·∇W/(r² + 0.01h²) lowers the nearest pairs (r = d₀, h = 1.5 d₀) by 2.2 %. The slip part of
//! the pairs adds a stress of its own that does not scale with 1 − β: its SPS viscosity,
//! which falls as 1/y over a log profile, and the marker's Shepard velocity, biased outwards
//! where the wall cuts its support, do not cancel across the mirror (about −0.6 % of ρu_τ²).
//! So the tolerance is 3 % of ρu_τ² at every β, the slip wall (β = 1) included. Measured:
//! −2.7 / −1.0 / −0.6 % of ρu_τ² at β = 0 / 0.8 / 1, at d₀ = 1/30 and 1/60 alike (the operator's
//! 2.1 % of (1 − β)ρu_τ² and the slip part's 0.6 % of ρu_τ²). With the fluid's full ν + ν_t,
//! the log layer's included, on the slip part it was −10.6 % at β = 0.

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

/// Lay the log-law profile on the channel's particles.
fn log_profile(sim: &mut Simulation<2>) {
    let f = &mut sim.state.fluid;
    for i in 0..f.len() {
        let z = f.pos[i][1];
        let y = z.min(1.0 - z);
        f.vel[i] = [U_TAU / KAPPA * (E_SMOOTH * y * U_TAU / NU).ln(), 0.0].into();
    }
}

/// The viscous load along x on each plate per unit area under a log-law profile. The profile
/// has no normal velocity, so the pairs' normal part is zero and the load is the jump's and the
/// tangential slip part's, whose SPS viscosity the forces recompute from the profile. The step
/// first fills the state's ν_t (the log layer's floor included) from the profile: were that
/// ν_t to reach the tangential part again, the load would read 10.6 % low.
fn plate_shear(beta: f64, d0: f64) -> [f64; 2] {
    let mut sim = channel(&[
        &format!("simulate.beta={beta}"),
        &format!("resolution.d0={d0}"),
    ]);
    log_profile(&mut sim);
    sim.step().unwrap_or_else(|e| panic!("{e}"));
    let nu_t = sim.state.nu_t.iter().copied().fold(0.0, f64::max);
    let log_layer = KAPPA * (1.0 - beta).sqrt() * U_TAU * 0.5 * d0;
    assert!(nu_t > log_layer, "the step's eddy viscosity {nu_t}");
    log_profile(&mut sim);
    let forces = sim.body_forces();
    [0, 1].map(|k| forces[k].pair.viscous[0] / PERIOD)
}

#[test]
fn a_log_law_profile_loads_each_plate_with_its_wall_shear() {
    let scale = RHO * U_TAU * U_TAU;
    for d0 in [1.0 / 30.0, 1.0 / 60.0] {
        for beta in [0.0, 0.8, 1.0] {
            let expected = (1.0 - beta) * scale;
            for tau in plate_shear(beta, d0) {
                let err = (tau - expected) / scale;
                eprintln!("d0 {d0} beta {beta}: {:+.3} % of rho u_tau^2", 100.0 * err);
                assert!(
                    err.abs() < 0.03,
                    "d0 {d0}, beta {beta}: {tau} Pa against {expected} Pa ({:+.2} % of {scale} Pa)",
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

/// With the wall law the no-slip bed slows the bore at the probe by what a smooth bed's shear
/// can: the slowdown s = u(β=1)/u(β=0) − 1 lies within 1–6 % at d₀ = 0.02 and 0.01. The log
/// law's u_τ ≈ 0.11 m/s under 2.3 m/s removes u_τ² t ≈ 0.0033 m²/s over the 0.27 s since the
/// front passed, 5 % of the mean of the 3 cm deep flow there; the probe at mid-depth reads the
/// local deficit, not the mean, hence the band. The two spacings' s agree within 2 points
/// (the β = 1 mean itself moves 2 % between them: 2.255 and 2.302 m/s). Measured 2.2 and
/// 2.6 %. Without the law s is
/// 38 and 42 % there, and 3.5 % at 0.0025 (the SPS layer C_s² d₀ U of the paper's wall thins
/// with d₀): it fails both.
#[test]
fn the_bores_no_slip_slowdown_is_the_log_laws_at_both_spacings() {
    let slowdown = |d0: f64| bore_probe(1.0, d0) / bore_probe(0.0, d0) - 1.0;
    let (coarse, fine) = (slowdown(0.02), slowdown(0.01));
    eprintln!("slowdown: {coarse:.4} at d0 0.02, {fine:.4} at 0.01");
    for s in [coarse, fine] {
        assert!((0.01..0.06).contains(&s), "slowdown {s}");
    }
    assert!((coarse - fine).abs() < 0.02, "{coarse} against {fine}");
}
