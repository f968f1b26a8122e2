//! The simulate stage: runs the ISPH wash-out of a case and writes, under
//! `outputs/<case>/simulate/`: `fluid.pvd` + `fluid_NNNNNN.vtu` frames, `walls.vtu` and
//! `markers.vtu` once, `solver.csv`, `gauges.csv`, `forces.csv` and `stage.json`.

use crate::config::model::{Case, GaugeKind};
use crate::io::{self, CsvTable, PvdCollection};
use crate::simulation::Simulation;
use std::path::Path;
use std::time::Instant;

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

pub struct Options {
    pub progress: bool,
    pub verbose: bool,
}

fn gauge_columns(case: &Case) -> Vec<String> {
    let mut cols = vec!["t".to_string()];
    for g in &case.output.gauges {
        match g.kind {
            GaugeKind::Velocity => {
                let axes: &[&str] = if case.dimension == 2 {
                    &["x", "z"]
                } else {
                    &["x", "y", "z"]
                };
                cols.extend(axes.iter().map(|a| format!("{}_u{a}", g.name)));
            }
            _ => cols.push(g.name.clone()),
        }
    }
    cols
}

fn force_columns<const D: usize>() -> Vec<String> {
    let axes: &[&str] = if D == 2 {
        &["x", "z"]
    } else {
        &["x", "y", "z"]
    };
    let mut c = vec!["t".to_string()];
    for part in ["pressure", "viscous"] {
        c.extend(axes.iter().map(|a| format!("walls_f{a}_{part}")));
    }
    c
}

/// Run the simulate stage of `case` into `dir`.
pub fn run<const D: usize>(case: &Case, dir: &Path, opt: &Options) -> anyhow::Result<Summary> {
    let start = Instant::now();
    let mut sim = Simulation::<D>::new(case)?;
    super::prepare(dir, |name| {
        name.starts_with("fluid_") && name.ends_with(".vtu")
    })?;
    io::write_vtu(&dir.join("walls.vtu"), &sim.state.walls.point_cloud())?;
    io::write_vtu(&dir.join("markers.vtu"), &sim.state.walls.marker_cloud())?;
    let mut pvd = PvdCollection::default();
    let mut solver = CsvTable::new(&[
        "t",
        "dt",
        "alpha",
        "iterations",
        "residual",
        "converged",
        "density_error",
        "u_max",
        "dt_limit",
        "wall_neighbors",
        "wall_assembly",
        "wall_solve",
        "wall_rest",
    ]);
    let mut gauges = CsvTable::new(&gauge_columns(case));
    let mut forces = CsvTable::new(&force_columns::<D>());
    let end = case.simulate.end_time;
    let interval = case.output.frame_interval;
    let bar = progress_bar(opt.progress, end);
    let mut frame = 0usize;
    let mut next_frame;
    let (mut iters, mut unconverged) = (0u64, 0u64);
    let mut warned_fixed = false;
    let write_frame = |sim: &Simulation<D>,
                       frame: usize,
                       pvd: &mut PvdCollection,
                       tables: [&CsvTable; 3]|
     -> anyhow::Result<()> {
        let name = format!("fluid_{frame:06}.vtu");
        io::write_vtu(&dir.join(&name), &sim.state.fluid.point_cloud())?;
        pvd.push(sim.state.time, name);
        pvd.write(&dir.join("fluid.pvd"))?;
        tables[0].write(&dir.join("solver.csv"))?;
        tables[1].write(&dir.join("gauges.csv"))?;
        tables[2].write(&dir.join("forces.csv"))?;
        Ok(())
    };
    let record = |sim: &Simulation<D>, gauges: &mut CsvTable, forces: &mut CsvTable| {
        let mut row = vec![sim.state.time];
        for g in &case.output.gauges {
            row.extend(sim.gauge(g));
        }
        gauges.push_row(&row);
        let f = sim.wall_force(|_| true);
        let mut row = vec![sim.state.time];
        row.extend(f.pressure.iter());
        row.extend(f.viscous.iter());
        forces.push_row(&row);
    };
    record(&sim, &mut gauges, &mut forces);
    write_frame(&sim, frame, &mut pvd, [&solver, &gauges, &forces])?;
    frame += 1;
    next_frame = if interval > 0.0 {
        interval
    } else {
        f64::INFINITY
    };
    let result = loop {
        if sim.state.time >= end - 1e-12 {
            break Ok(());
        }
        let rep = match sim.step() {
            Ok(r) => r,
            Err(e) => break Err(e),
        };
        iters += rep.iterations as u64;
        if !rep.converged {
            unconverged += 1;
            bar.println(format!(
                "warning: step {}: pressure solve did not converge ({} iterations, relative residual {:.2e} > {:.1e})",
                sim.state.step, rep.iterations, rep.residual, case.simulate.solver.tolerance
            ));
        }
        if let Some(fixed) = case.simulate.time_step.fixed {
            if fixed > rep.dt_limit && !warned_fixed {
                warned_fixed = true;
                bar.println(format!(
                    "warning: step {}: the fixed Δt {fixed:.3e} s exceeds the stability limit {:.3e} s (CFL/viscous/force)",
                    sim.state.step, rep.dt_limit
                ));
            }
        }
        let t = &rep.times;
        solver.push_row(&[
            sim.state.time,
            rep.dt,
            rep.alpha,
            rep.iterations as f64,
            rep.residual,
            if rep.converged { 1.0 } else { 0.0 },
            rep.density_error,
            rep.u_max,
            rep.dt_limit,
            t.neighbors,
            t.assembly,
            t.solve,
            t.rest,
        ]);
        let is_last = sim.state.time >= end - 1e-12;
        if sim.state.time >= next_frame - 1e-12 || is_last {
            record(&sim, &mut gauges, &mut forces);
            write_frame(&sim, frame, &mut pvd, [&solver, &gauges, &forces])?;
            frame += 1;
            if interval > 0.0 {
                while next_frame <= sim.state.time + 1e-12 {
                    next_frame += interval;
                }
            } else {
                next_frame = f64::INFINITY;
            }
        }
        bar.set_position((sim.state.time / end * 1000.0) as u64);
        let rate = sim.state.step as f64 / start.elapsed().as_secs_f64().max(1e-9);
        bar.set_message(format!(
            "t = {:.4} s, step {}, {rate:.1} steps/s, {} it",
            sim.state.time, sim.state.step, rep.iterations
        ));
    };
    bar.finish_and_clear();
    solver.write(&dir.join("solver.csv"))?;
    gauges.write(&dir.join("gauges.csv"))?;
    forces.write(&dir.join("forces.csv"))?;
    result?;
    let steps = sim.state.step;
    Ok(Summary {
        steps,
        time: sim.state.time,
        wall_seconds: start.elapsed().as_secs_f64(),
        fluid: sim.setup.fluid,
        walls: sim.setup.walls,
        frames: frame,
        mean_iterations: iters as f64 / steps.max(1) as f64,
        unconverged_solves: unconverged,
    })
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
