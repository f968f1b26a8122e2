//! `washout calibrate`: the paper's "simple hydrostatic pressure test" (§2.2) for the density
//! relaxation α, done by the program. A still tank is started from a jittered lattice (perfect
//! still water never drifts and would select α = 0, DESIGN §2) and run for the production number
//! of steps at each α; drift of the water column and pressure noise are reported.

use crate::analysis::{fit_hydrostatic, jitter, mean_height};
use crate::config::model::{Case, Relaxation};
use crate::simulation::Simulation;

#[derive(Debug, Clone)]
pub struct Trial {
    pub alpha: f64,
    /// Change of the column height 2Δz̄ in units of d₀ (compression shows as a drop).
    pub drift: f64,
    /// RMS deviation of the pressure from its linear fit, over ρ₀ g H.
    pub noise: f64,
    pub slope_ratio: f64,
    /// Mean of |ρ*/ρ_ref − 1| at the end.
    pub density_error: f64,
    /// The step and the quantity of a blow-up that ended the trial early.
    pub blew_up: Option<(u64, String)>,
}

pub fn trial<const D: usize>(case: &Case, alpha: f64, steps: u64) -> anyhow::Result<Trial> {
    let mut c = case.clone();
    c.simulate.relaxation = Relaxation::Alpha(alpha);
    let mut sim = Simulation::<D>::new(&c)?;
    let amplitude = 0.1 * sim.par.d0;
    jitter(&mut sim, amplitude, 0x5eed);
    let h0 = mean_height(&sim);
    let mut density_error = 0.0;
    let mut blew_up = None;
    for _ in 0..steps {
        match sim.step() {
            Ok(r) => density_error = r.density_error,
            Err(e) => {
                blew_up = Some((e.step, e.quantity));
                break;
            }
        }
    }
    let fit = fit_hydrostatic(&sim, case.fluid.gravity);
    Ok(Trial {
        alpha,
        drift: 2.0 * (mean_height(&sim) - h0) / sim.par.d0,
        noise: fit.noise,
        slope_ratio: fit.slope_ratio,
        density_error,
        blew_up,
    })
}

/// The recommended α: the least pressure noise among the trials whose drift stays within
/// 0.1 d₀; failing that, the least drift.
pub fn recommend(trials: &[Trial]) -> Option<Trial> {
    let ok = trials
        .iter()
        .filter(|t| t.blew_up.is_none() && t.drift.abs() <= 0.1);
    ok.min_by(|a, b| a.noise.total_cmp(&b.noise))
        .cloned()
        .or_else(|| {
            trials
                .iter()
                .filter(|t| t.blew_up.is_none())
                .min_by(|a, b| a.drift.abs().total_cmp(&b.drift.abs()))
                .cloned()
        })
}

pub fn run<const D: usize>(
    case: &Case,
    alphas: &[f64],
    steps: Option<u64>,
) -> anyhow::Result<String> {
    let probe = Simulation::<D>::new(case)?;
    let steps = steps.unwrap_or_else(|| (case.simulate.end_time / probe.state.dt).ceil() as u64);
    let mut out = format!(
        "calibrate {}: still tank from a lattice jittered by ±0.1 d0, {steps} steps per α\n\
         {:>8} {:>12} {:>12} {:>10} {:>12}\n",
        case.path.display(),
        "alpha",
        "drift [d0]",
        "p noise",
        "slope",
        "density err"
    );
    let mut trials = Vec::new();
    for &a in alphas {
        let t = trial::<D>(case, a, steps)?;
        out.push_str(&format!(
            "{:>8.4} {:>12.4} {:>12.3e} {:>10.4} {:>12.3e}{}\n",
            t.alpha,
            t.drift,
            t.noise,
            t.slope_ratio,
            t.density_error,
            match &t.blew_up {
                Some((step, quantity)) => format!("  (blew up at step {step}: {quantity})"),
                None => String::new(),
            }
        ));
        trials.push(t);
    }
    match recommend(&trials) {
        Some(t) => out.push_str(&format!(
            "recommended: alpha = {} (drift {:.3} d0, pressure noise {:.2e} of rho g H)",
            t.alpha, t.drift, t.noise
        )),
        None => out.push_str("no α ran without blowing up: check the case"),
    }
    Ok(out)
}
