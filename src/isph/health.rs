//! Blow-up detection: NaN, particles leaving the domain, density error or speed beyond their
//! bounds, or a fixed Δt beyond the measured Courant limit, stop the run with the step, the
//! quantity and the probable cause.

use super::{Params, State};
use crate::Vector;

#[derive(Debug, thiserror::Error)]
#[error("{event} at step {step} (t = {time:.6} s): {quantity}: {detail}. Probable cause: {cause}")]
pub struct BlowUpError {
    /// [`BLOW_UP`], or [`STOPPED`] for a run stopped before its parameters blow it up.
    pub event: &'static str,
    pub step: u64,
    pub time: f64,
    pub quantity: String,
    pub detail: String,
    pub cause: String,
}

pub const BLOW_UP: &str = "blow-up";
pub const STOPPED: &str = "stopped before a blow-up";

/// The largest Courant number Δt·U_max/h a fixed Δt may reach. Measured on dam_break_2d
/// (VALIDATION.md, "Stability at the extremes"): the lowest step Courant number of a run that
/// blew up was 1.06 (adaptive, cfl = 1, d₀ = 0.02) and 1.26 (fixed Δt 0.0125 s, d₀ = 0.04);
/// every run whose steps stayed at or below 1.0 finished.
pub const FIXED_DT_COURANT_BREAK: f64 = 1.0;

fn first_bad<const D: usize>(v: &[Vector<D>]) -> Option<usize> {
    v.iter().position(|x| !x.iter().all(|c| c.is_finite()))
}

/// Check the state after a step; `density_error` is the largest compression ρ*/ρ_ref − 1.
pub fn check<const D: usize>(
    par: &Params<D>,
    st: &State<D>,
    density_error: f64,
    u_max: f64,
) -> Result<(), BlowUpError> {
    let fail = |quantity: &str, detail: String, cause: &str| BlowUpError {
        event: BLOW_UP,
        step: st.step,
        time: st.time,
        quantity: quantity.into(),
        detail,
        cause: cause.into(),
    };
    let f = &st.fluid;
    let nan_cause = "the pressure solve diverged or Δt is beyond the stability limit; \
                     lower simulate.time_step.cfl (or the fixed Δt) and check simulate.solver";
    if let Some(i) = first_bad(&f.vel).or_else(|| first_bad(&f.pos)) {
        return Err(fail(
            "velocity/position",
            format!("not finite for particle {}", f.id[i]),
            nan_cause,
        ));
    }
    if let Some(i) = f.p.iter().position(|p| !p.is_finite()) {
        return Err(fail(
            "pressure",
            format!("not finite for particle {}", f.id[i]),
            nan_cause,
        ));
    }
    for (i, x) in f.pos.iter().enumerate() {
        if (0..D).any(|k| x[k] < par.domain_lo[k] || x[k] > par.domain_hi[k]) {
            return Err(fail(
                "position",
                format!(
                    "particle {} at {:?} left the domain {:?}..{:?}",
                    f.id[i],
                    x.as_slice(),
                    par.domain_lo.as_slice(),
                    par.domain_hi.as_slice()
                ),
                "it passed through a wall (too few wall layers, or Δt too large for the \
                 impact speed) or the domain bounds are too tight",
            ));
        }
    }
    if density_error.is_nan() || density_error > par.blow_up.max_density_error {
        return Err(fail(
            "density error",
            format!(
                "max compression ρ*/ρ_ref − 1 = {density_error:.3e} exceeds simulate.blow_up.max_density_error = {}",
                par.blow_up.max_density_error
            ),
            "compression the pressure solve does not remove: α too small, the solver \
             tolerance too loose, or Δt too large",
        ));
    }
    if let Some(dt) = par.time_step.fixed {
        let courant = dt * u_max / par.kernel.h;
        if courant > FIXED_DT_COURANT_BREAK {
            return Err(BlowUpError {
                event: STOPPED,
                ..fail(
                    "time step",
                    format!(
                        "the fixed Δt {dt:.3e} s gives a Courant number Δt·U_max/h = {courant:.3} \
                     (U_max = {u_max:.3} m/s, h = {:.4} m) for the next step, above \
                     {FIXED_DT_COURANT_BREAK}, where dam-break runs were measured to break \
                     (VALIDATION.md, \"Stability at the extremes\")",
                        par.kernel.h
                    ),
                    &format!(
                        "simulate.time_step.fixed is too large for this flow: lower it to at most \
                     {:.3e} s, or leave it out for the adaptive Δt",
                        FIXED_DT_COURANT_BREAK * par.kernel.h / u_max
                    ),
                )
            });
        }
    }
    if u_max > par.blow_up.max_speed {
        return Err(fail(
            "speed",
            format!(
                "max |u| = {u_max:.3e} m/s exceeds simulate.blow_up.max_speed = {} m/s",
                par.blow_up.max_speed
            ),
            "an instability: lower simulate.time_step.cfl, or raise the bound if such speeds are physical",
        ));
    }
    Ok(())
}
