//! The simulate stage: runs the ISPH wash-out of a case and writes, under
//! `outputs/<case>/simulate/`: `fluid.pvd` + `fluid_NNNNNN.vtu` frames, `walls.vtu` and
//! `markers.vtu` once (at the start); in a case with moving bodies also `walls.pvd` +
//! `walls_NNNNNN.vtu` (every wall particle at each frame) and `<body>.pvd` +
//! `<body>_NNNNNN.vtp`; `solver.csv`, `gauges.csv`, `forces.csv`, `flow.csv` (a case with an
//! inflow or outflow), `stage.json`, and the checkpoints `checkpoint.bin` /
//! `checkpoint.prev.bin` (see `io::checkpoint`). It starts from the voxelize stage's particle
//! file when that is usable (see [`super::handoff`]).

use super::outputs::{frame_index, Outputs};
use super::restart;
use crate::config::model::Case;
use crate::interrupt::{self, Interrupted};
use crate::io;
use crate::io::checkpoint::{self, CheckpointError, Problem};
use crate::simulation::Simulation;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// What a finished run reports.
#[derive(Debug, Clone)]
pub struct Summary {
    pub steps: u64,
    pub time: f64,
    pub wall_seconds: f64,
    pub fluid: usize,
    pub walls: usize,
    pub frames: usize,
    pub mean_iterations: f64,
    pub unconverged_solves: u64,
}

/// Whether a run continues from a checkpoint.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Resume {
    /// Start over (`washout simulate`).
    Never,
    /// Continue from the newest usable checkpoint, or fail (`washout simulate --resume`).
    Required,
    /// Continue if a usable checkpoint of the same inputs exists, else start over (`washout run`).
    IfPossible,
}

pub struct Options {
    pub progress: bool,
    pub verbose: bool,
    pub resume: Resume,
    /// The header the run's checkpoints carry (input hash, threads).
    pub header: checkpoint::Header,
    /// The command line that continues the run, for the interruption message.
    pub resume_command: String,
    /// The voxelize stage's particle file, or why the particles are rebuilt.
    pub particles: super::handoff::Source,
}

/// The outputs of a resumed run and the checkpoint it continues, or `None` to start over.
fn restore<const D: usize>(
    case: &Case,
    dir: &Path,
    opt: &Options,
    sim: &mut Simulation<D>,
) -> anyhow::Result<Option<(Outputs, PathBuf)>> {
    if opt.resume == Resume::Never {
        return Ok(None);
    }
    let loaded = restart::load::<D>(dir, &opt.header, case, sim.state.walls.len());
    let r = match (loaded, opt.resume) {
        (Ok(Some(r)), _) => r,
        (Ok(None), Resume::Required) => {
            return Err(CheckpointError {
                path: dir.join(checkpoint::SLOTS[1]),
                problem: Problem::Missing,
            }
            .into())
        }
        (Err(e), Resume::Required) => return Err(e.into()),
        (Ok(None), _) => return Ok(None),
        (Err(e), _) => {
            eprintln!("not resuming: {e}; starting over");
            return Ok(None);
        }
    };
    for e in &r.skipped {
        eprintln!("warning: {e}; using an older checkpoint");
    }
    if opt.progress {
        println!(
            "resuming from {} at t = {:.6} s (step {})",
            r.path.display(),
            r.state.time,
            r.state.step
        );
    }
    sim.state = r.state;
    Ok(Some((r.outputs, r.path)))
}

/// Run the simulate stage of `case` into `dir`.
pub fn run<const D: usize>(case: &Case, dir: &Path, opt: &Options) -> anyhow::Result<Summary> {
    let start = Instant::now();
    interrupt::install();
    let mut sim = match opt.particles.sets::<D>()? {
        Some((fluid, walls)) => Simulation::<D>::from_sets(case, fluid, walls)?,
        None => Simulation::<D>::new(case)?,
    };
    let walls = (
        sim.state.walls.point_cloud(),
        sim.state.walls.marker_cloud(),
    );
    let restored = restore(case, dir, opt, &mut sim)?;
    match &restored {
        Some((out, used)) => restart::roll_back(dir, used, out)?,
        None => super::prepare(dir, |name| {
            frame_index(name).is_some()
                || checkpoint::SLOTS.contains(&name)
                || restart::is_temporary(name)
        })?,
    }
    io::write_vtu(&dir.join("walls.vtu"), &walls.0)?;
    io::write_vtu(&dir.join("markers.vtu"), &walls.1)?;
    let mut out = match restored {
        Some((out, _)) => out,
        None => {
            // No gauge or force row at t = 0: the pressure exists only after the first solve
            // (a row of zero forces there put a step into the filtered history).
            let mut out = Outputs::new(case);
            out.frame(case, &sim, dir)?;
            out
        }
    };
    let end = case.simulate.end_time;
    let every = case.simulate.checkpoint;
    let wall_every = every
        .every_wall_minutes
        .map(|m| Duration::from_secs_f64(m * 60.0));
    let wall_before = out.counters.wall_seconds;
    let first_step = sim.state.step;
    let bar = progress_bar(opt.progress, end);
    let mut last_save = Instant::now();
    let result = loop {
        if sim.state.time >= end - 1e-12 {
            break Ok(());
        }
        let rep = match sim.step() {
            Ok(r) => r,
            Err(e) => break Err(e),
        };
        if !rep.converged {
            warn(&bar, opt.progress, format!(
                "warning: step {}: pressure solve did not converge ({} iterations, relative residual {:.2e} > {:.1e})",
                sim.state.step, rep.iterations, rep.residual, case.simulate.solver.tolerance
            ));
        }
        if !rep.coupling_converged {
            warn(&bar, opt.progress, format!(
                "warning: step {}: the body coupling's sub-iterations stopped at their limit ({} solves) before the loads and the body's acceleration agreed",
                sim.state.step, rep.sub_iterations
            ));
        }
        if let Some(fixed) = case.simulate.time_step.fixed {
            if fixed > rep.dt_limit && !out.counters.warned_fixed {
                out.counters.warned_fixed = true;
                warn(&bar, opt.progress, format!(
                    "warning: step {}: the fixed Δt {fixed:.3e} s exceeds the adaptive limit {:.3e} s (CFL/viscous/force); the run stops if Δt·U_max/h exceeds {}",
                    sim.state.step, rep.dt_limit, crate::isph::FIXED_DT_COURANT_BREAK
                ));
            }
        }
        out.push_step(sim.state.time, &rep);
        let time = sim.state.time;
        let last = time >= end - 1e-12;
        if time >= out.counters.next_probe - 1e-12 || last {
            out.probe(case, &sim);
        }
        if time >= out.counters.next_frame - 1e-12 || last {
            out.frame(case, &sim, dir)?;
        }
        let stop = interrupt::requested();
        let due = time >= out.counters.next_checkpoint - 1e-12
            || wall_every.is_some_and(|d| last_save.elapsed() >= d);
        if due || stop {
            if let Some(e) = every.every_time {
                while out.counters.next_checkpoint <= time + 1e-12 {
                    out.counters.next_checkpoint += e;
                }
            }
            out.counters.wall_seconds = wall_before + start.elapsed().as_secs_f64();
            restart::save(dir, &opt.header, &sim.state, &out)?;
            last_save = Instant::now();
        }
        if stop {
            bar.finish_and_clear();
            return Err(Interrupted {
                time,
                step: sim.state.step,
                resume: opt.resume_command.clone(),
            }
            .into());
        }
        bar.set_position((time / end * 1000.0) as u64);
        let rate = (sim.state.step - first_step) as f64 / start.elapsed().as_secs_f64().max(1e-9);
        bar.set_message(format!(
            "t = {time:.4} s, step {}, {rate:.1} steps/s, {} it",
            sim.state.step, rep.iterations
        ));
    };
    bar.finish_and_clear();
    out.flush(dir)?;
    result?;
    let steps = sim.state.step;
    let c = &out.counters;
    Ok(Summary {
        steps,
        time: sim.state.time,
        wall_seconds: wall_before + start.elapsed().as_secs_f64(),
        fluid: sim.setup.fluid,
        walls: sim.setup.walls,
        frames: c.frame as usize,
        mean_iterations: c.iterations as f64 / steps.max(1) as f64,
        unconverged_solves: c.unconverged,
    })
}

/// A warning above the progress bar, or on stderr where the bar is not drawn (not a terminal:
/// logs, pipes, CI), so that it is never lost; nothing with `-q`.
fn warn(bar: &indicatif::ProgressBar, show: bool, msg: String) {
    match (show, bar.is_hidden()) {
        (false, _) => {}
        (true, true) => eprintln!("{msg}"),
        (true, false) => bar.println(msg),
    }
}

fn progress_bar(show: bool, end: f64) -> indicatif::ProgressBar {
    if !show {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(1000);
    bar.set_style(
        indicatif::ProgressStyle::with_template(&format!(
            "{{elapsed_precise}} [{{bar:30}}] {{msg}} of {end} s, ETA {{eta}}"
        ))
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    bar
}
