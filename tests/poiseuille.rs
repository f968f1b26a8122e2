//! Slip and no-slip walls (eq. 12) in a periodic plane Poiseuille flow, 30 particles across.
//! β = 0: the exact transient profile of Morris, Fox & Zhu (1997), J. Comput. Phys. 136:214,
//! eq. 21, within 2 % (L2). β = 1: a plug u = F t (no wall shear). β = 0.8: eq. 12 puts the
//! wall particle's tangential velocity at (2β − 1) times the marker's: a Navier slip
//! u_s = b ∂u/∂n whose length grows as β/(1 − β) (b = β d/(1 − β) for a single layer at
//! distance d; `slip_length_and_wall_shear_follow_eq_12` measures the three layers' d_eff);
//! the start-up flow with that slip (series solution below) within 2 % (L2).
//! The profile runs end at t = 2 s; `no_slip_channel_holds_its_steady_state` runs to 10 s.

mod common;

use washout::simulation::Simulation;

const L: f64 = 1.0;
/// The case's body force F [m/s²], viscosity ν [m²/s] and density ρ [kg/m³].
const F: f64 = 0.8;
const NU: f64 = 0.1;
const RHO: f64 = 1000.0;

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

/// One run of the channel: the particles' (z, u_x) at its end, max |u_z|, the end time, d₀,
/// and at every step (t, τ_w): the viscous pair force of the water on the two plates along x
/// per unit area (the forces.csv `F_x` viscous part over the 0.3 m period), averaged over both.
struct Run {
    prof: Vec<(f64, f64)>,
    uz: f64,
    t: f64,
    d0: f64,
    shear: Vec<(f64, f64)>,
    /// The largest compression of any step (its report's `density_error`).
    worst_density_error: f64,
}

fn run(beta: f64, t_end: f64) -> Run {
    let case = common::case(
        "poiseuille_2d.yaml",
        &[
            &format!("simulate.beta={beta}"),
            &format!("simulate.end_time={t_end}"),
        ],
    );
    let period = case.domain.max[0] - case.domain.min[0];
    let mut sim = Simulation::<2>::new(&case).unwrap();
    let (mut shear, mut worst_density_error) = (Vec::new(), 0.0f64);
    while sim.state.time < t_end - 1e-12 {
        let report = sim.step().unwrap_or_else(|e| panic!("{e}"));
        worst_density_error = worst_density_error.max(report.density_error);
        let f = sim.body_forces();
        let tau = (f[0].pair.viscous[0] + f[1].pair.viscous[0]) / (2.0 * period);
        shear.push((sim.state.time, tau));
    }
    let f = &sim.state.fluid;
    Run {
        prof: (0..f.len()).map(|i| (f.pos[i][1], f.vel[i][0])).collect(),
        uz: f.vel.iter().map(|v| v[1].abs()).fold(0.0, f64::max),
        t: sim.state.time,
        d0: sim.par.d0,
        shear,
        worst_density_error,
    }
}

fn l2_error(prof: &[(f64, f64)], exact: impl Fn(f64) -> f64) -> f64 {
    let num: f64 = prof.iter().map(|(z, u)| (u - exact(*z)).powi(2)).sum();
    let den: f64 = prof.iter().map(|(z, _)| exact(*z).powi(2)).sum();
    (num / den).sqrt()
}

#[test]
fn no_slip_matches_the_exact_transient_profile() {
    let Run { prof, uz, t, .. } = run(0.0, 2.0);
    let e = l2_error(&prof, |z| exact(z, t, F, NU));
    eprintln!("β = 0: L2 error {e:.4} at t = {t:.3} s, max |u_z| = {uz:.2e}");
    assert!(e < 0.02, "L2 error {e}");
    assert!(uz < 0.01, "spurious vertical velocity {uz}");
}

/// The channel holds its steady state: β = 0 to t = 10 s, one viscous time L²/ν (the slowest
/// transient mode is down to e^{−π²} = 5·10⁻⁵ of its start), the profile within 2 % (L2) of
/// Morris et al.'s and the largest compression of the summation density (ρ/ρ_ref − 1, the
/// step report's `density_error`) under 1 % at every step. Without shifting the sheared rows
/// cluster beside the floor from t ≈ 5 s and the run stops on a compression of 0.50 at 7.8 s. Measured 2026-12-24 (with the
/// case's shifting): L2 1.1 % at t = 10 s, density error at most 0.69 %; run on to 20 s it
/// stays there (0.24 %, u_max 1.0007 m/s against 1).
#[test]
fn no_slip_channel_holds_its_steady_state() {
    let Run {
        prof,
        t,
        worst_density_error: worst,
        ..
    } = run(0.0, 10.0);
    let e = l2_error(&prof, |z| exact(z, t, F, NU));
    eprintln!("β = 0 at t = {t:.3} s: L2 error {e:.4}, largest density error {worst:.2e}");
    assert!(e < 0.02, "L2 error {e}");
    assert!(worst < 0.01, "density error {worst}");
}

#[test]
fn slip_gives_a_plug_profile() {
    let Run { prof, t, .. } = run(1.0, 0.5);
    let plug = F * t;
    let e = l2_error(&prof, |_| plug);
    let spread = prof.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max)
        - prof.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    eprintln!("β = 1: L2 error to u = F t {e:.2e}, spread {spread:.2e} of {plug}");
    assert!(e < 0.02, "L2 error {e}");
    assert!(spread < 0.02 * plug, "profile not flat: spread {spread}");
}

/// Start-up flow between walls with Navier slip u = b ∂u/∂n (both walls): the steady profile
/// F/(2ν)[z(L − z) + bL] minus Σ c_n cos(k_n ζ) e^{−ν k_n² t}, ζ = z − L/2, with
/// cot(k_n L/2) = b k_n (the Robin condition) and c_n the projection of the steady profile on the
/// modes (orthogonal by Sturm–Liouville), integrated numerically.
fn navier_slip_exact(t: f64, f: f64, nu: f64, b: f64) -> impl Fn(f64) -> f64 {
    let steady = move |z: f64| f / (2.0 * nu) * (z * (L - z) + b * L);
    let pi = std::f64::consts::PI;
    let modes: Vec<(f64, f64)> = (0..40)
        .map(|n| {
            // Root of g(k) = cos(kL/2) − b k sin(kL/2) in (2nπ/L, (2n+1)π/L), by bisection.
            let g = |k: f64| (k * L / 2.0).cos() - b * k * (k * L / 2.0).sin();
            let (mut lo, mut hi) = (2.0 * n as f64 * pi / L + 1e-12, (2 * n + 1) as f64 * pi / L);
            for _ in 0..100 {
                let mid = 0.5 * (lo + hi);
                if g(lo) * g(mid) <= 0.0 {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            let k = 0.5 * (lo + hi);
            let m = 1000;
            let (mut num, mut den) = (0.0, 0.0);
            for i in 0..m {
                let zz = (i as f64 + 0.5) * L / m as f64;
                let phi = (k * (zz - L / 2.0)).cos();
                num += steady(zz) * phi;
                den += phi * phi;
            }
            (k, num / den * (-nu * k * k * t).exp())
        })
        .collect();
    move |z| {
        steady(z)
            - modes
                .iter()
                .map(|(k, c)| c * (k * (z - L / 2.0)).cos())
                .sum::<f64>()
    }
}

/// The Navier slip length b ≥ 0 whose start-up profile is closest (L2) to `prof` at time t,
/// and that L2 error (golden-section-like ternary search on [0, 1] m).
fn fit_slip_length(prof: &[(f64, f64)], t: f64) -> (f64, f64) {
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..40 {
        let (a, b) = (lo + (hi - lo) / 3.0, hi - (hi - lo) / 3.0);
        let ea = l2_error(prof, navier_slip_exact(t, F, NU, a));
        let eb = l2_error(prof, navier_slip_exact(t, F, NU, b));
        if ea < eb {
            hi = b;
        } else {
            lo = a;
        }
    }
    let b = 0.5 * (lo + hi);
    (b, l2_error(prof, navier_slip_exact(t, F, NU, b)))
}

#[test]
fn partial_slip_lies_between_no_slip_and_slip() {
    let beta = 0.8;
    let Run { prof, t, d0, .. } = run(beta, 2.0);
    let (f, nu) = (F, NU);
    let u_max = f * L * L / (8.0 * nu);
    for (z, u) in &prof {
        assert!(
            *u <= f * t + 0.01 * u_max,
            "u({z}) = {u} above the plug {}",
            f * t
        );
        assert!(
            *u >= exact(*z, t, f, nu) + 0.01 * u_max,
            "u({z}) = {u} not above no-slip"
        );
    }
    let e_noslip = l2_error(&prof, |z| exact(z, t, f, nu));
    let (b_fit, e_fit) = fit_slip_length(&prof, t);
    let b_est = beta * 0.5 * d0 / (1.0 - beta);
    eprintln!(
        "β = 0.8: best-fit slip length {b_fit:.4} m (L2 {e_fit:.4}) vs single-layer estimate {b_est:.4} m; L2 to no-slip {e_noslip:.4}"
    );
    assert!(e_noslip > 0.05, "β = 0.8 should slip measurably");
}

/// Wall shear stress ρν ∂u/∂z at the wall (z = 0) of the start-up flow with Navier slip b.
fn navier_slip_shear(t: f64, b: f64) -> f64 {
    let u = navier_slip_exact(t, F, NU, b);
    let dz = 1e-5;
    RHO * NU * (u(dz) - u(0.0)) / dz
}

/// RMS of τ_w(t)/τ_exact(t) − 1 over 0.1 ≤ t ≤ 2 s (every tenth step).
fn shear_error(shear: &[(f64, f64)], b: f64) -> f64 {
    let pts: Vec<_> = shear
        .iter()
        .filter(|s| s.0 >= 0.1)
        .step_by(10)
        .map(|&(t, tau)| (tau / navier_slip_shear(t, b) - 1.0).powi(2))
        .collect();
    (pts.iter().sum::<f64>() / pts.len() as f64).sqrt()
}

/// Eq. 12 sets the wall particle's tangential velocity to (2β − 1) times its marker's. On a
/// wall whose markers all read a linear profile u = u_s + γ z this is a Navier slip whose
/// length grows as β/(1 − β): b(β) = d_eff β/(1 − β) + b₀, with d_eff and b₀ set by the
/// lattice and the kernel alone (the single first layer would give d₀/2 and 0; the three
/// layers mirror the profile at their own markers, 1.5 and 2.5 d₀ into the water). b fitted
/// to the profile at t = 2 s for β = 0.5 and 0.8 fixes d_eff and b₀; b at β = 0.9 must then be
/// their prediction within 5 % (each fitted profile's L2 residual must stay under 1 %; measured
/// under 0.7 %, which moves b by under 2 %). And the wall shear stress — the viscous pair
/// force on the plates, read independently of the profile — follows the start-up flow with the fitted slip within 2 % RMS over
/// 0.1–2 s at each β, where the no-slip flow's shear is more than 10 % off at β = 0.8: the
/// shear falls with β as the slip length says. Measured 2026-12-24: d_eff = 0.754 d₀,
/// b₀ = −0.053 d₀, b(0.9) 0.2242 m against 0.2243 predicted (−0.06 %); shear 0.37 / 0.67 /
/// 0.98 % off at β = 0.5 / 0.8 / 0.9 (with the case's shifting; 0.33 / 0.63 / 0.93 without) (1.61 and 3.98 % at 0.8 and 0.9 while the forces paired
/// uⁿ⁺¹ with the walls' mirror of uⁿ), 25 % off the no-slip flow's at 0.8.
#[test]
fn slip_length_and_wall_shear_follow_eq_12() {
    let betas = [0.5, 0.8, 0.9];
    let runs: Vec<Run> = betas.iter().map(|&b| run(b, 2.0)).collect();
    let fits: Vec<(f64, f64)> = runs.iter().map(|r| fit_slip_length(&r.prof, r.t)).collect();
    let d0 = runs[0].d0;
    let ratio = |b: f64| b / (1.0 - b);
    let d_eff = (fits[1].0 - fits[0].0) / (ratio(betas[1]) - ratio(betas[0]));
    let b0 = fits[0].0 - d_eff * ratio(betas[0]);
    let predicted = d_eff * ratio(betas[2]) + b0;
    for (k, beta) in betas.iter().enumerate() {
        let (b, e) = fits[k];
        let es = shear_error(&runs[k].shear, b);
        let e0 = shear_error(&runs[k].shear, 0.0);
        eprintln!(
            "β = {beta}: slip length {b:.4} m = {:.3} d0 (profile L2 {e:.4}); wall shear RMS \
             {:.2} % off the slip flow's, {:.2} % off the no-slip flow's",
            b / d0,
            100.0 * es,
            100.0 * e0
        );
        assert!(
            e < 0.01,
            "β = {beta}: profile L2 {e} to the best Navier slip"
        );
        assert!(es < 0.02, "β = {beta}: wall shear {es} off the slip flow's");
    }
    eprintln!(
        "d_eff = {:.3} d0, b0 = {:.3} d0; β = 0.9: predicted {predicted:.4} m, fitted {:.4} m \
         ({:+.2} %)",
        d_eff / d0,
        b0 / d0,
        fits[2].0,
        100.0 * (fits[2].0 / predicted - 1.0)
    );
    assert!((fits[2].0 / predicted - 1.0).abs() < 0.05);
    assert!(shear_error(&runs[1].shear, 0.0) > 0.10);
}
