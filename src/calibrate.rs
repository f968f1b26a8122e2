//! `washout calibrate`: the paper's "simple hydrostatic pressure test using the same settings on
//! its time increment and the resolution" (§2.2, below eq. 4) for the density relaxation α,
//! done by the program. From any case it builds that case's still tank
//! ([`still_tank`]: its water, resolution and scheme, its production Δt fixed, its production
//! number of steps), starts it from a jittered lattice (perfect still water never drifts and
//! would select α = 0, DESIGN §2) and reports for each α the drift of the water column, the
//! pressure noise and the largest compression.

use crate::analysis::{fit_hydrostatic, jitter, mean_height};
use crate::config::model::{Case, Domain, Region, Relaxation, Solid};
use crate::simulation::Simulation;

/// The drift a recommended α may leave, in d₀ (the hydrostatic test's surface bound is 0.1 d₀).
const MAX_DRIFT: f64 = 0.1;
/// The fitted slope's bound, |slope/ρg − 1| (the hydrostatic test's 1 %).
const MAX_SLOPE_ERROR: f64 = 0.01;
/// The compression a recommended α may leave at the end: 1 %, the density variation weakly
/// compressible SPH is built to stay within (Monaghan 1994: c₀ ≥ 10 U_max).
const MAX_COMPRESSION: f64 = 0.01;
/// Horizontal extent of the still tank in d₀ at least (2D; each horizontal axis in 3D).
const MIN_WIDTH: f64 = 20.0;

#[derive(Debug, Clone)]
pub struct Trial {
    pub alpha: f64,
    /// Change of the column height 2Δz̄ in units of d₀ (compression shows as a drop).
    pub drift: f64,
    /// RMS deviation of the pressure from its linear fit, over ρ₀ g H, at the end.
    pub noise: f64,
    pub slope_ratio: f64,
    /// The largest compression max(ρ*/ρ_ref − 1) at the first step: the jitter's (NaN when no
    /// step ran).
    pub first_compression: f64,
    /// The largest compression at the last step: what the density term left of it.
    pub compression: f64,
    /// The step and the quantity of a blow-up that ended the trial early.
    pub blew_up: Option<(u64, String)>,
}

impl Trial {
    /// Ran to the end with the column within [`MAX_DRIFT`], the slope within
    /// [`MAX_SLOPE_ERROR`] and the jitter's compression relaxed below [`MAX_COMPRESSION`].
    pub fn holds(&self) -> bool {
        self.blew_up.is_none()
            && self.first_compression.is_finite()
            && self.drift.abs() <= MAX_DRIFT
            && (self.slope_ratio - 1.0).abs() <= MAX_SLOPE_ERROR
            && self.compression <= MAX_COMPRESSION
    }
}

/// A case's still tank and how it is run.
#[derive(Debug, Clone)]
pub struct StillTank {
    pub case: Case,
    /// Water depth H and the tank's horizontal extent [m].
    pub depth: f64,
    pub width: f64,
    /// The production Δt (fixed in the tank) and the speed it was taken at [m/s].
    pub dt: f64,
    pub speed: f64,
    /// The production number of steps: the case's end time at that Δt (without the extra
    /// steps `cost` counts for a free body, whose speed the tank has not).
    pub steps: u64,
}

/// The still tank of `case`: its fluid, resolution and `simulate` settings (boundary, β,
/// turbulence, shifting, solver, dead band) with Δt fixed at the case's production Δt
/// (`cost::pace`: the limit at the speed the run reaches), in an open tank whose water is as
/// deep as the vertical extent of the case's water at the start (2D: max(H/2, 20 d₀) wide; 3D:
/// 20 d₀ each way). No bodies, inflow, outflow, periodic axes, body force, gauges or post.
/// An error for a case without gravity, whose still water has no hydrostatic pressure to test.
pub fn still_tank<const D: usize>(case: &Case) -> anyhow::Result<StillTank> {
    if case.fluid.gravity <= 0.0 {
        anyhow::bail!(
            "{}: fluid.gravity is {}: the still-water test needs gravity (calibrate α on a case \
             with the production resolution and Δt under gravity)",
            case.path.display(),
            case.fluid.gravity
        );
    }
    let sim = Simulation::<D>::new(case)?;
    let pace = crate::cost::pace(case, &sim);
    let d0 = sim.par.d0;
    let z = D - 1;
    let (lo, hi) = crate::analysis::height_range(&sim);
    // Simulation::new has filled the regions and any inflow buffer, and refuses a case
    // without water.
    let depth = (((hi - lo) / d0).round() + 1.0).max(2.0) * d0;
    let width = if D == 2 {
        (0.5 * depth / d0).round().max(MIN_WIDTH) * d0
    } else {
        MIN_WIDTH * d0
    };
    let mut top = vec![width; D];
    top[z] = depth;
    let mut rim = top.clone();
    rim[z] = depth + 10.0 * d0;
    let margin = 4.0 * sim.par.radius + 2.0 * d0;
    let mut c = case.clone();
    c.fluid.body_force = vec![0.0; D];
    c.fluid.regions = vec![Region {
        min: vec![0.0; D],
        max: top,
        velocity: vec![0.0; D],
        carve: false,
        mesh: None,
    }];
    c.domain = Domain {
        periodic: Vec::new(),
        min: vec![-margin; D],
        max: rim.iter().map(|x| x + margin).collect(),
    };
    c.walls = vec![Solid::Tank {
        min: vec![0.0; D],
        max: rim,
        open_top: true,
    }];
    c.wall_names = vec!["tank".to_string()];
    c.bodies = vec![None];
    c.inflow = None;
    c.outflow = None;
    c.output.gauges.clear();
    c.post = None;
    c.simulate.time_step.fixed = Some(pace.dt);
    Ok(StillTank {
        case: c,
        depth,
        width,
        dt: pace.dt,
        speed: pace.speed,
        steps: (case.simulate.end_time / pace.dt).ceil() as u64,
    })
}

pub fn trial<const D: usize>(tank: &Case, alpha: f64, steps: u64) -> anyhow::Result<Trial> {
    let mut c = tank.clone();
    c.simulate.relaxation = Relaxation::Alpha(alpha);
    let mut sim = Simulation::<D>::new(&c)?;
    let amplitude = 0.1 * sim.par.d0;
    jitter(&mut sim, amplitude, 0x5eed);
    let h0 = mean_height(&sim);
    let (mut first_compression, mut compression) = (None, 0.0);
    let mut blew_up = None;
    for _ in 0..steps {
        match sim.step() {
            Ok(r) => {
                first_compression.get_or_insert(r.density_error);
                compression = r.density_error;
            }
            Err(e) => {
                blew_up = Some((e.step, e.quantity));
                break;
            }
        }
    }
    let fit = fit_hydrostatic(&sim, tank.fluid.gravity);
    Ok(Trial {
        alpha,
        drift: 2.0 * (mean_height(&sim) - h0) / sim.par.d0,
        noise: fit.noise,
        slope_ratio: fit.slope_ratio,
        first_compression: first_compression.unwrap_or(f64::NAN),
        compression,
        blew_up,
    })
}

/// The recommended α: the least pressure noise among the trials that [hold](Trial::holds)
/// (in practice the least α that relaxes the water to within 1 % of its density over the run:
/// more relaxation only adds noise); None when none does.
pub fn recommend(trials: &[Trial]) -> Option<&Trial> {
    trials
        .iter()
        .filter(|t| t.holds())
        .min_by(|a, b| a.noise.total_cmp(&b.noise))
}

pub fn run<const D: usize>(
    case: &Case,
    alphas: &[f64],
    steps: Option<u64>,
) -> anyhow::Result<String> {
    let tank = still_tank::<D>(case)?;
    let steps = steps.unwrap_or(tank.steps);
    let mut out = format!(
        "calibrate {}: its still tank, water {:.4} m deep and {:.4} m wide, d0 = {} m, \
         Δt = {:.3e} s fixed (the case's at U ≈ {:.2} m/s), {steps} steps per α (the case's {}), \
         from a lattice jittered by ±0.1 d0\n\
         {:>8} {:>12} {:>12} {:>12} {:>10} {:>18}\n",
        case.path.display(),
        tank.depth,
        tank.width,
        tank.case.resolution.d0,
        tank.dt,
        tank.speed,
        tank.steps,
        "alpha",
        "tau [s]",
        "drift [d0]",
        "p noise",
        "slope",
        "compression first/last"
    );
    let mut trials = Vec::new();
    for &a in alphas {
        let t = trial::<D>(&tank.case, a, steps)?;
        out.push_str(&format!(
            "{:>8.4} {:>12.3e} {:>12.4} {:>12.3e} {:>10.4} {:>9.2e} {:>9.2e}{}\n",
            t.alpha,
            tank.dt / t.alpha,
            t.drift,
            t.noise,
            t.slope_ratio,
            t.first_compression,
            t.compression,
            match &t.blew_up {
                Some((step, quantity)) => format!("  (blew up at step {step}: {quantity})"),
                None => String::new(),
            }
        ));
        trials.push(t);
    }
    match recommend(&trials) {
        Some(t) => {
            let tau = if t.alpha > 0.0 {
                format!(
                    "; or simulate.alpha_tau = {:.3e} s at this Δt",
                    tank.dt / t.alpha
                )
            } else {
                String::new()
            };
            out.push_str(&format!(
                "recommended: alpha = {} (simulate.alpha{tau}), drift {:.3} d0, pressure noise \
                 {:.2e} of rho g H",
                t.alpha, t.drift, t.noise
            ));
        }
        None => out.push_str(&format!(
            "no α holds the still water: none ran its {steps} steps with the column within \
             {MAX_DRIFT} d0, the pressure slope within {:.0} % of rho g and the compression \
             relaxed below {:.0} % (blow-ups, drift or a bent slope: particle shifting, \
             simulate.shifting, or a smaller Δt; compression left: a larger α)",
            100.0 * MAX_SLOPE_ERROR,
            100.0 * MAX_COMPRESSION
        )),
    }
    Ok(out)
}
