//! What the simulate driver keeps between steps besides the simulation state: the tables and
//! frame list it rewrites, and its counters. All of it goes into a checkpoint, so a resumed run
//! writes exactly what an uninterrupted one would.

use super::body_rows::{body_columns, body_layout, body_row, BodyLayout};
use crate::config::model::{Case, GaugeKind};
use crate::forces::BodyForce;
use crate::io::binary::{Reader, Writer};
use crate::io::state_codec::{decode_pvd, decode_table, encode_pvd, encode_table};
use crate::io::{self, CsvTable, IoError, PvdCollection};
use crate::isph::StepReport;
use crate::simulation::Simulation;
use std::path::{Path, PathBuf};

/// The driver's counters.
#[derive(Debug, Clone, PartialEq)]
pub struct Counters {
    /// Index of the next frame file.
    pub frame: u64,
    /// Simulated time of the next frame (0 before frame 0).
    pub next_frame: f64,
    /// Simulated time of the next gauge and force rows (0: the first row is after step 1).
    pub next_probe: f64,
    /// Simulated time of the next checkpoint (infinite without `every_time`).
    pub next_checkpoint: f64,
    /// Pressure-solver iterations and unconverged solves so far.
    pub iterations: u64,
    pub unconverged: u64,
    /// Whether the fixed-Δt warning was given.
    pub warned_fixed: bool,
    /// Wall-clock seconds of the run up to the checkpoint (summed over resumes).
    pub wall_seconds: f64,
}

/// The output tables and frame list of a run, with the counters.
#[derive(Debug, Clone, PartialEq)]
pub struct Outputs {
    pub pvd: PvdCollection,
    pub solver: CsvTable,
    pub gauges: CsvTable,
    pub forces: CsvTable,
    /// bodies.csv (stages::body_rows); written only when the case has moving bodies.
    pub bodies: CsvTable,
    /// The moving bodies and their supports (bodies.csv, `<body>.pvd`); from the case, not
    /// saved.
    pub layout: BodyLayout,
    /// flow.csv (scenario::flow), only for a case with an inflow or an outflow.
    pub flow: Option<CsvTable>,
    pub counters: Counters,
}

const SOLVER_COLUMNS: [&str; 16] = [
    "t",
    "dt",
    "alpha",
    "iterations",
    "residual",
    "converged",
    "density_error",
    "u_max",
    "dt_limit",
    "wall_contacts",
    "squeezed",
    "coupling_solves",
    "wall_neighbors",
    "wall_assembly",
    "wall_solve",
    "wall_rest",
];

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

/// forces.csv: t, then per solid b (the case's wall names): the total pair force and its
/// moment `b_Fx, b_Fz, b_My` (3D: `b_Fx, b_Fy, b_Fz, b_Mx, b_My, b_Mz`), its pressure and
/// viscous parts `b_Fx_p …`, `b_Fx_v …`, and the surface integral with its moment `b_Fx_s …`.
/// Forces on the solid (by the fluid) in N (2D: N/m), moments about the solid's centre.
fn force_columns(case: &Case) -> Vec<String> {
    let (axes, moments): (&[&str], &[&str]) = if case.dimension == 2 {
        (&["x", "z"], &["y"])
    } else {
        (&["x", "y", "z"], &["x", "y", "z"])
    };
    let mut c = vec!["t".to_string()];
    for b in &case.wall_names {
        let names = |kind: &str, of: &[&str], suffix: &str| -> Vec<String> {
            of.iter()
                .map(|a| format!("{b}_{kind}{a}{suffix}"))
                .collect()
        };
        let forces = |suffix: &str| names("F", axes, suffix);
        let torques = |suffix: &str| names("M", moments, suffix);
        for part in [
            forces(""),
            torques(""),
            forces("_p"),
            forces("_v"),
            forces("_s"),
            torques("_s"),
        ] {
            c.extend(part);
        }
    }
    c
}

/// The values of [`force_columns`] at one time.
fn force_row<const D: usize>(time: f64, forces: &[BodyForce<D>]) -> Vec<f64> {
    let moments = |m: &[f64; 3]| if D == 2 { vec![m[1]] } else { m.to_vec() };
    let mut row = vec![time];
    for f in forces {
        row.extend(f.pair.total().iter());
        row.extend(moments(&f.pair.moment));
        row.extend(f.pair.pressure.iter().chain(f.pair.viscous.iter()));
        row.extend(f.surface.iter());
        row.extend(moments(&f.surface_moment));
    }
    row
}

/// Moves `next` past `time` by whole `interval`s; an interval of 0 stops (`next` = +∞).
fn advance(next: &mut f64, interval: f64, time: f64) {
    if interval > 0.0 {
        while *next <= time + 1e-12 {
            *next += interval;
        }
    } else {
        *next = f64::INFINITY;
    }
}

/// The name of frame `k`, and the frame index of a file name.
pub fn frame_name(k: u64) -> String {
    format!("fluid_{k:06}.vtu")
}

/// The frame index of a frame file: `fluid_<k>.vtu`, the wall particles' `walls_<k>.vtu`
/// (a case with moving bodies), or a moving body's `<body>_<k>.vtp` (six digits).
pub fn frame_index(name: &str) -> Option<u64> {
    let stem = name
        .strip_suffix(".vtu")
        .or_else(|| name.strip_suffix(".vtp"))?;
    let (_, k) = stem.rsplit_once('_')?;
    (k.len() == 6 && k.bytes().all(|b| b.is_ascii_digit()))
        .then(|| k.parse().ok())
        .flatten()
}

/// A moving body's frame file: `<body>_<k>.vtp`, the same k as the fluid's frame.
fn body_frame_name(body: &str, k: u64) -> String {
    format!("{body}_{k:06}.vtp")
}

/// The wall particles' frame file of a case with moving bodies, the same k as the fluid's.
fn walls_frame_name(k: u64) -> String {
    format!("walls_{k:06}.vtu")
}

/// A collection of `name(k)` at the fluid's frame times.
fn collection(fluid: &PvdCollection, name: impl Fn(u64) -> String) -> PvdCollection {
    let mut pvd = PvdCollection::new();
    for (k, (t, _)) in fluid.entries.iter().enumerate() {
        pvd.push(*t, name(k as u64));
    }
    pvd
}

impl Outputs {
    /// Empty tables for `case`, before frame 0.
    pub fn new(case: &Case) -> Self {
        let layout = body_layout(case);
        Outputs {
            pvd: PvdCollection::new(),
            solver: CsvTable::new(&SOLVER_COLUMNS),
            gauges: CsvTable::new(&gauge_columns(case)),
            forces: CsvTable::new(&force_columns(case)),
            bodies: CsvTable::new(&body_columns(case.dimension, &layout)),
            layout,
            // Moving walls can squeeze water out of a closing gap (isph::contact).
            flow: (case.inflow.is_some()
                || case.outflow.is_some()
                || case.bodies.iter().any(Option::is_some))
            .then(|| CsvTable::new(&crate::scenario::flow::COLUMNS)),
            counters: Counters {
                frame: 0,
                next_frame: 0.0,
                next_probe: 0.0,
                next_checkpoint: case.simulate.checkpoint.every_time.unwrap_or(f64::INFINITY),
                iterations: 0,
                unconverged: 0,
                warned_fixed: false,
                wall_seconds: 0.0,
            },
        }
    }

    fn files(&self, dir: &Path) -> Vec<(PathBuf, &CsvTable)> {
        let mut files = vec![
            (dir.join("solver.csv"), &self.solver),
            (dir.join("gauges.csv"), &self.gauges),
            (dir.join("forces.csv"), &self.forces),
        ];
        if !self.layout.is_empty() {
            files.push((dir.join("bodies.csv"), &self.bodies));
        }
        files.extend(self.flow.iter().map(|t| (dir.join("flow.csv"), t)));
        files
    }

    /// Rewrite the frame lists and the tables (each atomically). In a case with moving bodies,
    /// `walls.pvd` lists the wall particles and each body's `<body>.pvd` its surfaces, at the
    /// fluid's frame times.
    pub fn flush(&self, dir: &Path) -> Result<(), IoError> {
        self.pvd.write(&dir.join("fluid.pvd"))?;
        if !self.layout.is_empty() {
            collection(&self.pvd, walls_frame_name).write(&dir.join("walls.pvd"))?;
        }
        for (body, _) in &self.layout {
            collection(&self.pvd, |k| body_frame_name(body, k))
                .write(&dir.join(format!("{body}.pvd")))?;
        }
        for (path, table) in self.files(dir) {
            table.write(&path)?;
        }
        Ok(())
    }

    /// One row of solver.csv for the step just taken.
    pub fn push_step(&mut self, time: f64, rep: &StepReport) {
        let t = &rep.times;
        self.counters.iterations += rep.iterations as u64;
        self.counters.unconverged += u64::from(!rep.converged);
        self.solver.push_row(&[
            time,
            rep.dt,
            rep.alpha,
            rep.iterations as f64,
            rep.residual,
            if rep.converged { 1.0 } else { 0.0 },
            rep.density_error,
            rep.u_max,
            rep.dt_limit,
            rep.wall_contacts as f64,
            rep.squeezed as f64,
            rep.sub_iterations as f64,
            t.neighbors,
            t.assembly,
            t.solve,
            t.rest,
        ]);
    }

    /// Gauge and force rows at this time (every `output.probe_interval`).
    pub fn probe<const D: usize>(&mut self, case: &Case, sim: &Simulation<D>) {
        let time = sim.state.time;
        let mut row = vec![time];
        for g in &case.output.gauges {
            row.extend(sim.gauge(g));
        }
        self.gauges.push_row(&row);
        self.forces.push_row(&force_row(time, &sim.body_forces()));
        if !self.layout.is_empty() {
            self.bodies.push_row(&body_row(&self.layout, sim));
        }
        if let Some(flow) = &mut self.flow {
            flow.push_row(&crate::scenario::flow::row(&sim.par, &sim.state));
        }
        match case.output.probe_interval {
            // Every step.
            0.0 => self.counters.next_probe = time,
            every => advance(&mut self.counters.next_probe, every, time),
        }
    }

    /// The next frame file and the rewritten tables.
    pub fn frame<const D: usize>(
        &mut self,
        case: &Case,
        sim: &Simulation<D>,
        dir: &Path,
    ) -> Result<(), IoError> {
        let time = sim.state.time;
        let name = frame_name(self.counters.frame);
        io::write_vtu(&dir.join(&name), &sim.state.fluid.point_cloud())?;
        if !self.layout.is_empty() {
            io::write_vtu(
                &dir.join(walls_frame_name(self.counters.frame)),
                &sim.state.walls.point_cloud(),
            )?;
        }
        for (solid, surface) in sim.coupling.surfaces(&sim.state.bodies) {
            let body = &case.wall_names[solid as usize];
            io::write_vtp(
                &dir.join(body_frame_name(body, self.counters.frame)),
                &surface,
            )?;
        }
        self.pvd.push(time, name);
        self.counters.frame += 1;
        advance(
            &mut self.counters.next_frame,
            case.output.frame_interval,
            time,
        );
        self.flush(dir)
    }

    pub fn encode(&self, w: &mut Writer) {
        let Outputs {
            pvd,
            solver,
            gauges,
            forces,
            bodies,
            // From the case, not state.
            layout: _,
            flow,
            counters,
        } = self;
        let Counters {
            frame,
            next_frame,
            next_probe,
            next_checkpoint,
            iterations,
            unconverged,
            warned_fixed,
            wall_seconds,
        } = counters;
        encode_pvd(w, pvd);
        for t in [solver, gauges, forces, bodies] {
            encode_table(w, t);
        }
        w.bool(flow.is_some());
        if let Some(t) = flow {
            encode_table(w, t);
        }
        w.u64(*frame);
        w.f64(*next_frame);
        w.f64(*next_probe);
        w.f64(*next_checkpoint);
        w.u64(*iterations);
        w.u64(*unconverged);
        w.bool(*warned_fixed);
        w.f64(*wall_seconds);
    }

    /// Decode what [`Outputs::encode`] wrote; the tables must have the columns `case` writes.
    pub fn decode(r: &mut Reader, case: &Case) -> Result<Self, String> {
        let fresh = Outputs::new(case);
        let pvd = decode_pvd(r)?;
        let solver = decode_table(r, fresh.solver.header(), "solver table")?;
        let gauges = decode_table(r, fresh.gauges.header(), "gauge table")?;
        let forces = decode_table(r, fresh.forces.header(), "force table")?;
        let bodies = decode_table(r, fresh.bodies.header(), "body table")?;
        let has_flow = r.bool("flow table flag")?;
        let flow = match (&fresh.flow, has_flow) {
            (Some(t), true) => Some(decode_table(r, t.header(), "flow table")?),
            (None, false) => None,
            (Some(_), false) => return Err("no flow table, this case writes one".into()),
            (None, true) => return Err("a flow table, this case writes none".into()),
        };
        let counters = Counters {
            frame: r.u64("frame counter")?,
            next_frame: r.f64("next frame time")?,
            next_probe: r.f64("next probe time")?,
            next_checkpoint: r.f64("next checkpoint time")?,
            iterations: r.u64("iteration count")?,
            unconverged: r.u64("unconverged count")?,
            warned_fixed: r.bool("fixed-step warning flag")?,
            wall_seconds: r.f64("wall seconds")?,
        };
        let listed = pvd.entries.len() as u64;
        if listed != counters.frame {
            return Err(format!(
                "the frame list has {listed} entries for {} frames",
                counters.frame
            ));
        }
        Ok(Outputs {
            pvd,
            solver,
            gauges,
            forces,
            bodies,
            layout: fresh.layout,
            flow,
            counters,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_names_round_trip() {
        assert_eq!(frame_name(12), "fluid_000012.vtu");
        assert_eq!(frame_index("fluid_000012.vtu"), Some(12));
        assert_eq!(frame_index("fluid.pvd"), None);
        assert_eq!(frame_index("fluid_x.vtu"), None);
        assert_eq!(body_frame_name("box", 12), "box_000012.vtp");
        assert_eq!(frame_index("box_000012.vtp"), Some(12));
        assert_eq!(frame_index("surface_1.vtp"), None);
        assert_eq!(walls_frame_name(3), "walls_000003.vtu");
        assert_eq!(frame_index("walls_000003.vtu"), Some(3));
        assert_eq!(frame_index("walls.vtu"), None);
    }
}
