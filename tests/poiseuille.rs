//! Slip and no-slip walls (eq. 12) in a periodic plane Poiseuille flow, 30 particles across.
//! β = 0: the exact transient profile of Morris, Fox & Zhu (1997), J. Comput. Phys. 136:214,
//! eq. 21, within 2 % (L2). β = 1: a plug u = F t (no wall shear). β = 0.8: eq. 12 puts the
//! wall particle's tangential velocity at (2β − 1) times the marker's, which on the wall
//! surface (halfway, distance d each side) is a Navier slip u_s = b ∂u/∂n with slip length
//! b = β d/(1 − β); the steady profile is then u = F/(2ν) [z(L − z) + bL], within 2 %.

mod common;

use washout::simulation::Simulation;

const L: f64 = 1.0;

/// Morris et al. (1997) eq. 21 for walls at z = 0 and z = L.
fn exact(z: f64, t: f64, f: f64, nu: f64) -> f64 {
    let mut u = f / (2.0 * nu) * z * (L - z);
    for n in 0..200 {
        let k = (2 * n + 1) as f64;
        let pi = std::f64::consts::PI;
        u -= 4.0 * f * L * L / (nu * pi.powi(3) * k.powi(3))
            * (pi * z * k / L).sin()
            * (-(k * k) * pi * pi * nu * t / (L * L)).exp();
    }
    u
}

/// Run to `t_end`, return the particles' (z, u_x), u_z max, and the case.
fn run(beta: f64, t_end: f64) -> (Vec<(f64, f64)>, f64, f64, f64) {
    let case = common::case(
        "poiseuille_2d.yaml",
        &[&format!("simulate.beta={beta}"), &format!("simulate.end_time={t_end}")],
    );
    let mut sim = Simulation::<2>::new(&case).unwrap();
    while sim.state.time < t_end - 1e-12 {
        sim.step().unwrap_or_else(|e| panic!("{e}"));
    }
    let f = &sim.state.fluid;
    let prof = (0..f.len()).map(|i| (f.pos[i][1], f.vel[i][0])).collect();
    let uz = f.vel.iter().map(|v| v[1].abs()).fold(0.0, f64::max);
    (prof, uz, sim.state.time, sim.par.d0)
}

fn l2_error(prof: &[(f64, f64)], exact: impl Fn(f64) -> f64) -> f64 {
    let num: f64 = prof.iter().map(|(z, u)| (u - exact(*z)).powi(2)).sum();
    let den: f64 = prof.iter().map(|(z, _)| exact(*z).powi(2)).sum();
    (num / den).sqrt()
}

#[test]
fn no_slip_matches_the_exact_transient_profile() {
    let (prof, uz, t, _) = run(0.0, 2.0);
    let e = l2_error(&prof, |z| exact(z, t, 0.8, 0.1));
    eprintln!("β = 0: L2 error {e:.4} at t = {t:.3} s, max |u_z| = {uz:.2e}");
    assert!(e < 0.02, "L2 error {e}");
    assert!(uz < 0.01, "spurious vertical velocity {uz}");
}

#[test]
fn slip_gives_a_plug_profile() {
    let (prof, _, t, _) = run(1.0, 0.5);
    let plug = 0.8 * t;
    let e = l2_error(&prof, |_| plug);
    let spread = prof.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max)
        - prof.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    eprintln!("β = 1: L2 error to u = F t {e:.2e}, spread {spread:.2e} of {plug}");
    assert!(e < 0.02, "L2 error {e}");
    assert!(spread < 0.02 * plug, "profile not flat: spread {spread}");
}

#[test]
fn partial_slip_follows_the_navier_slip_length_of_eq_12() {
    let beta = 0.8;
    let (prof, _, t, d0) = run(beta, 8.0);
    let b = beta * 0.5 * d0 / (1.0 - beta);
    let steady = |z: f64| 0.8 / (2.0 * 0.1) * (z * (L - z) + b * L);
    let e = l2_error(&prof, steady);
    let noslip_u = 0.8 / (8.0 * 0.1);
    let slip = prof
        .iter()
        .filter(|(z, _)| *z < d0)
        .map(|p| p.1)
        .sum::<f64>()
        / prof.iter().filter(|(z, _)| *z < d0).count() as f64;
    eprintln!("β = 0.8: slip length b = {b:.4} m, L2 error to the Navier-slip profile {e:.4} at t = {t}, near-wall u = {slip:.4} (no-slip centre {noslip_u})");
    assert!(e < 0.02, "L2 error {e}");
}
