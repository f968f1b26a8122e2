//! `washout bench`: throughput on the 2D dam break at a ladder of d₀ and on one 3D case —
//! wall time per simulated second, particle-steps per second, the share of each phase, mean
//! solver iterations and peak memory (DESIGN §4; numbers go to BENCHMARKS.md).

use crate::config::{self, model::Case};
use crate::isph::PhaseTimes;
use crate::simulation::Simulation;
use std::path::Path;
use std::time::Instant;

pub struct Sample {
    pub label: String,
    pub particles: usize,
    pub steps: u64,
    pub simulated: f64,
    pub wall: f64,
    pub times: PhaseTimes,
    pub iterations: f64,
    pub peak_mb: f64,
}

/// Peak resident memory of the process in MB (VmHWM), reset before each run where Linux allows.
fn peak_mb() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1)?.parse::<f64>().ok())
        })
        .map(|kb| kb / 1024.0)
        .unwrap_or(f64::NAN)
}

fn reset_peak() {
    let _ = std::fs::write("/proc/self/clear_refs", "5");
}

pub fn measure<const D: usize>(label: &str, case: &Case, duration: f64) -> anyhow::Result<Sample> {
    reset_peak();
    let mut sim = Simulation::<D>::new(case)?;
    let start = Instant::now();
    let mut times = PhaseTimes::default();
    let mut iters = 0usize;
    while sim.state.time < duration {
        let r = sim.step()?;
        times += r.times;
        iters += r.iterations;
    }
    Ok(Sample {
        label: label.into(),
        particles: sim.state.fluid.len() + sim.state.walls.len(),
        steps: sim.state.step,
        simulated: sim.state.time,
        wall: start.elapsed().as_secs_f64(),
        times,
        iterations: iters as f64 / sim.state.step.max(1) as f64,
        peak_mb: peak_mb(),
    })
}

pub fn table(samples: &[Sample]) -> String {
    let mut out = String::from(
        "| case | particles | steps | wall s per simulated s | particle-steps/s | neighbours | assembly | solve | rest | mean iterations | peak MB |\n|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for s in samples {
        let t = &s.times;
        let total = (t.neighbors + t.assembly + t.solve + t.rest).max(1e-12);
        let pct = |x: f64| format!("{:.0} %", 100.0 * x / total);
        out.push_str(&format!(
            "| {} | {} | {} | {:.2} | {:.3e} | {} | {} | {} | {} | {:.1} | {:.0} |\n",
            s.label,
            s.particles,
            s.steps,
            s.wall / s.simulated,
            s.particles as f64 * s.steps as f64 / s.wall,
            pct(t.neighbors),
            pct(t.assembly),
            pct(t.solve),
            pct(t.rest),
            s.iterations,
            s.peak_mb
        ));
    }
    out
}

pub fn run(d0s: &[f64], duration: f64) -> anyhow::Result<String> {
    let mut samples = Vec::new();
    for &d0 in d0s {
        let set = config::parse_override(&format!("resolution.d0={d0}"))?;
        let case = config::load_case(Path::new("cases/dam_break_2d.yaml"), &[set])?;
        samples.push(measure::<2>(
            &format!("dam_break_2d d0={d0}"),
            &case,
            duration,
        )?);
        eprintln!(
            "{}",
            table(&samples[samples.len() - 1..])
                .lines()
                .last()
                .unwrap_or("")
        );
    }
    let case = config::load_case(Path::new("cases/hydrostatic_3d.yaml"), &[])?;
    samples.push(measure::<3>("hydrostatic_3d", &case, duration)?);
    Ok(format!(
        "simulated {duration} s per run, {} threads\n{}",
        rayon::current_num_threads(),
        table(&samples)
    ))
}
