//! Adaptive Δt (DESIGN §2): Δt = min(C_cfl h/U_max, C_ν h²/ν_eff, C_f √(h/|f|_max), Δt_max),
//! U_max measured every step, |f|_max the particles' whole acceleration of the last step
//! (pressure included, isph::step; never below the explicit forces'): with the explicit part
//! alone a heaving box's corners and an impact outran Δt (VALIDATION.md, "Stability at the
//! extremes"). A fixed Δt is used as given but checked against these limits.

use super::Params;

/// The limits for the next step.
pub fn limit<const D: usize>(par: &Params<D>, u_max: f64, nu_max: f64, f_max: f64) -> f64 {
    let ts = &par.time_step;
    let h = par.kernel.h;
    let mut dt = ts.max;
    if u_max > 0.0 {
        dt = dt.min(ts.cfl * h / u_max);
    }
    if nu_max > 0.0 {
        dt = dt.min(ts.viscous * h * h / nu_max);
    }
    if f_max > 0.0 {
        dt = dt.min(ts.force * (h / f_max).sqrt());
    }
    dt
}

/// Δt of the first step, from the initial velocities and the body forces.
pub fn initial_dt<const D: usize>(par: &Params<D>, u_max: f64) -> f64 {
    par.time_step
        .fixed
        .unwrap_or_else(|| limit(par, u_max, par.nu, par.accel.norm()))
}
