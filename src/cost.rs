//! What a run will cost, before it runs (`washout check`, issue 8): steps, pressure-solve
//! iterations, wall time and memory. The wall time is measured, not guessed: a few steps of
//! the scene are timed on this machine and its threads (with the driver's probes), then scaled
//! by the estimated steps and by how much dearer a step gets when the water flows (more solve
//! iterations, an inflow's particles). Checked against the runs of every case in VALIDATION.md
//! ("Cost estimate").

use crate::config::model::{BodyCoupling, BodySupportKind, Case};
use crate::neighbors::CellGrid;
use crate::simulation::Simulation;
use crate::Vector;
use std::time::Instant;

/// The relative cost of a particle-step: `BASE + PER_ITERATION` × the solve's iterations, in
/// µs on 2 threads, fitted to the dam break at d₀ = 0.04 and 0.02 (6.0 and 8.0 µs at 14.5 and
/// 24.8 iterations, BENCHMARKS.md). Only the ratio matters: it scales the measured step.
const BASE: f64 = 3.2;
const PER_ITERATION: f64 = 0.19;
/// BiCGSTAB–ILU(0) iterations of a flowing case ≈ this × N_fluid^(1/D), particles across the
/// water (dam break: 14.5 / 24.8 / 46 at 35 / 71 / 141 across; bore: 11.9 / 20.9 at 39 / 71;
/// surge: 37 a solve at 114).
const ITERATIONS_PER_ACROSS: f64 = 0.35;
/// A free force-coupled body (held by no anchor or bearing: floating, or resting on a
/// `ground`) needs the coupling's sub-iterations, more of them once it moves than at the
/// start: its solve
/// iterations a step grow by [`FREE_BODY_ITERATIONS`] over the timed ones and Δt falls by
/// [`FREE_BODY_STEPS`]. Both measured on the floating and the sinking box (d₀ = 0.01, first
/// second), the only cases with such bodies, so not an independent check: since the force
/// limit on the whole acceleration 173 and 289 iterations a step against 138 and 146 timed
/// (1.25× and 1.98×, geometric mean 1.57; before it 378 and 298); 153 and 210 (to its blow-up)
/// steps against 103 estimated without the factor (1.49× and above 2.04×).
const FREE_BODY_ITERATIONS: f64 = 1.6;
const FREE_BODY_STEPS: f64 = 1.7;
/// Steps timed (after one untimed step that warms the caches and the solver): up to
/// [`TIMED_STEPS`], or fewer once [`TIMED_SECONDS`] have passed. Five, because a body's δp
/// solves come every few steps (the pivoted box: 0, 58, 1, 0, 1 iterations; two steps gave it
/// 29 a step against 5.4 over the run and a wall time 2.3× too long).
const TIMED_STEPS: usize = 5;
const TIMED_SECONDS: f64 = 5.0;
/// A scene of more particles is timed at a coarser spacing, the same case with d₀ scaled so
/// that it holds about this many, and the step's time scaled back by the particle count and
/// the solve's iterations (which grow as the particles across, N^(1/D)): timing a step builds
/// its neighbour lists, PPE matrix and ILU(0) factor, and at the full 1.35·10⁶ particles of
/// girder_real_voxelize_3d that took 7.1 GB and 68 s (VALIDATION.md, "Cost estimate").
const TIMED_PARTICLES: usize = 200_000;
/// The coarse scene may hold this much more than the cap.
const COARSE_SLACK: f64 = 1.25;
/// Bytes of the process before any particle (binary, thread pool, tables): the still tank's
/// 11.5 MB peak less its 1254 particles.
const BASE_BYTES: f64 = 8.5e6;

#[derive(Debug, Clone)]
pub struct Estimate {
    pub particles: usize,
    /// The tallest lateral free face of the initial water [m] (see [`free_face_height`]).
    pub free_face: f64,
    /// Mean neighbours of a fluid particle at the start.
    pub neighbours: f64,
    /// The particles an inflow makes a second and by the end, and those of them the estimate
    /// counts (with an outflow, at most what fills the reach to it).
    pub inflow_per_second: f64,
    pub inflow_made: f64,
    pub inflow_particles: f64,
    /// The speed the Δt limit is taken at: the initial velocity plus the free fall over the
    /// tallest lateral free face of the water (zero for water at rest against walls) or a PMS
    /// body's fall, whichever is faster, neither above g × the end time.
    pub speed: f64,
    pub dt: f64,
    pub steps: f64,
    pub iterations: f64,
    /// The wall time of a step as timed at the start (scaled to the case's spacing when timed
    /// coarser), and the steps timed (0 when a timed step failed: the estimate is then the
    /// particle count × [`BASE`] µs a step).
    pub step_seconds: f64,
    pub timed_steps: usize,
    /// The spacing and particle count the steps were timed at: the case's own, or coarser
    /// above [`TIMED_PARTICLES`].
    pub timed_d0: f64,
    pub timed_particles: usize,
    pub wall_seconds: f64,
    pub memory_mb: f64,
}

/// Bytes a fluid and a wall particle hold at `neighbors` fluid neighbours a fluid particle: the
/// state, the neighbour lists with their kernel values, the matrix rows and the ILU(0) factor,
/// the solver's vectors. Fitted to the peak resident memory of the runs (VALIDATION.md, "Cost
/// estimate"): 3.0 and 1.25 kB at 27 neighbours (2D still tank and dam break), 12.4 and 3.65 kB
/// at 79 (3D still tank and bore).
fn bytes_per_particle(neighbors: f64) -> (f64, f64) {
    (200.0 + 140.0 * neighbors, 100.0 + 45.0 * neighbors)
}

/// The speed a PMS body reaches falling or rising in water from its centre's height above
/// the water's lowest particle, at the reduced gravity g |ρ_s − ρ_w|/ρ_s: the water it
/// displaces moves about as fast. Qiu's falling solid (0.13 m, 2120 kg/m³) reaches 1.2 m/s; its
/// run's Δt fell to 0.6 of the one the water's free fall gave.
fn pms_body_speed<const D: usize>(sim: &Simulation<D>, g: f64) -> f64 {
    let f = &sim.state.fluid;
    let z = D - 1;
    let floor = f.pos.iter().map(|x| x[z]).fold(f64::INFINITY, f64::min);
    let first = sim.coupling.force_bodies();
    sim.state.bodies[first..]
        .iter()
        .zip(&sim.par.pms_density)
        .map(|(s, &rho_s)| {
            let reduced = g * (rho_s - sim.par.rho0).abs() / rho_s;
            (2.0 * reduced * (s.body.position[z] - floor).max(0.0)).sqrt()
        })
        .fold(0.0, f64::max)
}

/// Height of the tallest lateral free face of the initial water: the vertical extent of the
/// fluid particles with no fluid or wall particle one d₀ beside them horizontally (a dam-break
/// column's side, a storage's front), plus d₀. Water that touches walls on every side has none.
pub fn free_face_height<const D: usize>(sim: &Simulation<D>) -> f64 {
    let d0 = sim.par.d0;
    let fluid = &sim.state.fluid.pos;
    let particles: Vec<Vector<D>> = fluid.iter().chain(&sim.state.walls.pos).copied().collect();
    if particles.is_empty() {
        return 0.0;
    }
    let grid = CellGrid::new(&particles, 0.5 * d0, &sim.par.periodic);
    let mut found = Vec::new();
    let mut occupied = |p: &Vector<D>| {
        found.clear();
        grid.neighbors_into(p, &mut found);
        !found.is_empty()
    };
    let z = D - 1;
    let (lo, hi) = fluid
        .iter()
        .filter(|x| {
            (0..z).any(|k| {
                [-1.0, 1.0].iter().any(|s| {
                    let mut p = **x;
                    p[k] += s * d0;
                    !occupied(&p)
                })
            })
        })
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x[z]), b.max(x[z]))
        });
    if hi >= lo {
        hi - lo + d0
    } else {
        0.0
    }
}

/// Time up to [`TIMED_STEPS`] steps of `sim` (after one more), with the driver's probes: the
/// mean wall time and solve iterations of a step and the steps timed, or `None` if a step
/// fails.
fn time_steps<const D: usize>(case: &Case, sim: &mut Simulation<D>) -> Option<(f64, f64, usize)> {
    let mut probes = crate::stages::outputs::Outputs::new(case);
    sim.step().ok()?;
    let clock = Instant::now();
    let mut iterations = 0;
    let mut steps = 0;
    while steps < TIMED_STEPS && (steps == 0 || clock.elapsed().as_secs_f64() < TIMED_SECONDS) {
        iterations += sim.step().ok()?.iterations;
        probes.probe(case, sim);
        steps += 1;
    }
    let n = steps as f64;
    Some((
        clock.elapsed().as_secs_f64() / n,
        iterations as f64 / n,
        steps,
    ))
}

/// A step of `sim`'s scene timed as [`time_steps`] does, on `sim` itself up to
/// [`COARSE_SLACK`] × `cap` particles and above them on the case rebuilt at a coarser d₀
/// holding about `cap`, scaled back: (wall time of a step, solve iterations of a step, steps
/// timed, d₀ and particles timed).
fn time_scene<const D: usize>(
    case: &Case,
    sim: &mut Simulation<D>,
    particles: usize,
    cap: usize,
) -> Option<(f64, f64, usize, f64, usize)> {
    if particles as f64 <= COARSE_SLACK * cap as f64 {
        let (seconds, iterations, steps) = time_steps(case, sim)?;
        return Some((seconds, iterations, steps, sim.par.d0, particles));
    }
    // Walls thin out more slowly than the water (a shell over a volume), so the first
    // coarsening can leave more than the slack allows: coarsen again, at most twice.
    let mut coarse = case.clone();
    let mut n = particles;
    let mut small;
    let mut builds = 0;
    loop {
        coarse.resolution.d0 *= (n as f64 / cap as f64).powf(1.0 / D as f64);
        small = Simulation::<D>::new(&coarse).ok()?;
        n = small.state.fluid.len() + small.state.walls.len();
        builds += 1;
        if n as f64 <= COARSE_SLACK * cap as f64 || builds == 3 {
            break;
        }
    }
    let (seconds, iterations, steps) = time_steps(&coarse, &mut small)?;
    let ratio = particles as f64 / n as f64;
    let fine_iterations = iterations * ratio.powf(1.0 / D as f64);
    let seconds = seconds * ratio * (BASE + PER_ITERATION * fine_iterations)
        / (BASE + PER_ITERATION * iterations);
    Some((seconds, fine_iterations, steps, coarse.resolution.d0, n))
}

/// How fast a case runs in simulated time: the speed its Δt limit is taken at, that Δt and the
/// steps to its end time (what [`estimate`] and `washout calibrate` share).
#[derive(Debug, Clone, Copy)]
pub struct Pace {
    /// The tallest lateral free face of the initial water [m] (see [`free_face_height`]).
    pub free_face: f64,
    /// See [`Estimate::speed`].
    pub speed: f64,
    pub dt: f64,
    /// Steps to the end time: end time / Δt, times [`FREE_BODY_STEPS`] with a free body.
    pub steps: f64,
    /// A force-coupled body free to move (its Δt falls as it moves: [`FREE_BODY_STEPS`]; its
    /// sub-iterations: [`FREE_BODY_ITERATIONS`]).
    pub free_body: bool,
}

/// The [`Pace`] of `sim` as set up (no step is taken).
pub fn pace<const D: usize>(case: &Case, sim: &Simulation<D>) -> Pace {
    let par = &sim.par;
    let g = par.accel.norm();
    let end_time = case.simulate.end_time;
    let inflow = par.inflow.as_ref().map_or(0.0, |b| b.velocity.norm());
    let free_face = free_face_height(sim);
    // A fall lasts at most the run: within t = T nothing falls faster than g T (a 0.02 s run
    // of girder_real_voxelize_3d's 1 m block was estimated at 8 steps against the 2 it took).
    let fall = (2.0 * g * free_face).sqrt().max(pms_body_speed(sim, g));
    let speed = sim.state.fluid.max_speed().max(inflow) + fall.min(g * end_time);
    let dt = par
        .time_step
        .fixed
        .unwrap_or_else(|| crate::isph::timestep_limit(par, speed, par.nu, g));
    // A PMS body has no sub-iterations: its added mass is in the one projection.
    let free_body = case.bodies.iter().flatten().any(|b| {
        b.coupling == BodyCoupling::Force
            && !b.supports.iter().any(|s| {
                matches!(
                    s.kind,
                    BodySupportKind::Anchor { .. } | BodySupportKind::Bearing { .. }
                )
            })
    });
    let steps = (end_time / dt).ceil() * if free_body { FREE_BODY_STEPS } else { 1.0 };
    Pace {
        free_face,
        speed,
        dt,
        steps,
        free_body,
    }
}

/// The estimate for `sim` as set up, to the case's end time. Steps `sim` (it is spent).
pub fn estimate<const D: usize>(case: &Case, sim: &mut Simulation<D>) -> Estimate {
    estimate_timing_at_most(case, sim, TIMED_PARTICLES)
}

/// [`estimate`], timing a scene of more than `cap` particles at a coarser spacing.
fn estimate_timing_at_most<const D: usize>(
    case: &Case,
    sim: &mut Simulation<D>,
    cap: usize,
) -> Estimate {
    let par = &sim.par;
    let end_time = case.simulate.end_time;
    let nf = sim.state.fluid.len();
    let particles = nf + sim.state.walls.len();
    // An inflow makes a layer every d₀ it travels; with an outflow, the water it adds is at
    // most what fills the reach from the buffer to the outflow plane at the buffer's section
    // (the rest is deleted there).
    let inflow_per_second = par
        .inflow
        .as_ref()
        .map_or(0.0, |b| b.layer.len() as f64 * b.velocity.norm() / par.d0);
    let inflow_made = inflow_per_second * end_time;
    let inflow_particles = match (&par.inflow, par.outflow) {
        (Some(b), Some(x)) => {
            let reach = b.layer.len() as f64 * (x - b.hi[0]).max(0.0) / par.d0;
            inflow_made.min((reach - nf as f64).max(0.0))
        }
        _ => inflow_made,
    };
    let Pace {
        free_face,
        speed,
        dt,
        steps,
        free_body,
    } = pace(case, sim);
    let nb = sim.neighborhood();
    let mean_nb = nb.fluid.total_pairs() as f64 / nf.max(1) as f64;
    let (fluid_bytes, wall_bytes) = bytes_per_particle(mean_nb);
    let memory_mb = (BASE_BYTES
        + fluid_bytes * (nf as f64 + inflow_particles)
        + wall_bytes * sim.state.walls.len() as f64)
        / 1e6;
    // The run's mean water particle count: an inflow's particles grow linearly with time.
    let mean_fluid = nf as f64 + 0.5 * inflow_particles;
    let (step_seconds, timed_iterations, timed_steps, timed_d0, timed_particles) =
        time_scene(case, sim, particles, cap).unwrap_or((
            particles as f64 * BASE * 1e-6,
            0.0,
            0,
            case.resolution.d0,
            particles,
        ));
    let iterations = if free_body {
        FREE_BODY_ITERATIONS * timed_iterations
    } else if speed > 0.0 {
        (ITERATIONS_PER_ACROSS * mean_fluid.powf(1.0 / D as f64)).max(timed_iterations)
    } else {
        timed_iterations
    };
    // A step's work is in the rows of the water and of the walls it wets (a dry wall's row is
    // p = 0 alone, and no fluid pair loops over it): an inflow's water wets new bed as it
    // spreads, so the work grows as the water, not as all the particles. surge_washout_3d's
    // steps grew 3.6x from the start (19 500 to 57 700 water particles beside 74 462 walls,
    // 1.17x the iterations' cost); counting every wall as well had its wall time at 0.40.
    let growth = mean_fluid * (BASE + PER_ITERATION * iterations)
        / (nf.max(1) as f64 * (BASE + PER_ITERATION * timed_iterations));
    Estimate {
        particles,
        free_face,
        neighbours: mean_nb,
        inflow_per_second,
        inflow_made,
        inflow_particles,
        speed,
        dt,
        steps,
        iterations,
        step_seconds,
        timed_steps,
        timed_d0,
        timed_particles,
        wall_seconds: steps * step_seconds * growth,
        memory_mb,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn dam_break() -> (Case, Simulation<2>) {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/dam_break_2d.yaml");
        let set = crate::config::parse_override("resolution.d0=0.04").unwrap();
        let case = crate::config::load_case(&path, &[set]).unwrap();
        let sim = Simulation::<2>::new(&case).unwrap();
        (case, sim)
    }

    /// A run shorter than its fall: the column's free fall over its 2 m face would reach
    /// 6.26 m/s, but in 0.02 s nothing falls faster than 0.196 m/s, so Δt is the case's
    /// Δt_max (0.01 s) and the estimate is the 2 steps the run takes.
    #[test]
    fn a_short_run_is_estimated_at_the_speed_its_fall_reaches() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/dam_break_2d.yaml");
        let sets = ["resolution.d0=0.04", "simulate.end_time=0.02"]
            .map(|s| crate::config::parse_override(s).unwrap());
        let case = crate::config::load_case(&path, &sets).unwrap();
        let mut sim = Simulation::<2>::new(&case).unwrap();
        let e = estimate(&case, &mut sim);
        assert!((e.speed - 9.81 * 0.02).abs() < 1e-12, "{e:?}");
        assert_eq!(e.steps, 2.0, "{e:?}");
    }

    /// Above the cap the steps are timed on the same case at a coarser d₀ holding about cap
    /// particles (at most 25 % over it, and not under half of it), and the estimate
    /// keeps the full scene's particles, Δt and steps, which do not depend on the timing; a
    /// scene within the slack over the cap is timed as it is.
    #[test]
    fn a_scene_over_the_cap_is_timed_coarser_and_scaled() {
        let (case, mut full) = dam_break();
        let whole = estimate(&case, &mut full);
        assert_eq!(whole.timed_particles, whole.particles);
        assert_eq!(whole.timed_d0, 0.04);
        let (case, mut capped) = dam_break();
        let cap = 600;
        let coarse = estimate_timing_at_most(&case, &mut capped, cap);
        assert!(coarse.timed_steps > 0, "{coarse:?}");
        let held = coarse.timed_particles as f64 / cap as f64;
        assert!((0.5..=COARSE_SLACK).contains(&held), "{coarse:?}");
        assert!(coarse.timed_d0 > 0.04 * 1.5, "{coarse:?}");
        assert_eq!(
            (coarse.particles, coarse.steps, coarse.dt),
            (whole.particles, whole.steps, whole.dt)
        );
        assert!(coarse.step_seconds > 0.0 && coarse.wall_seconds.is_finite());
        // Over the cap but within its slack: timed as it is, not left untimed.
        let (case, mut near) = dam_break();
        let within = estimate_timing_at_most(&case, &mut near, whole.particles * 9 / 10);
        assert!(within.timed_steps > 0, "{within:?}");
        assert_eq!(within.timed_particles, within.particles);
    }
}
