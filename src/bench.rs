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
pub fn peak_mb() -> f64 {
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

/// The runs of one case: the median run by wall time, and the spread of the wall times.
pub struct Repeated {
    pub median: Sample,
    pub min_wall: f64,
    pub max_wall: f64,
    pub runs: usize,
}

fn median_of(mut runs: Vec<Sample>) -> Repeated {
    runs.sort_by(|a, b| a.wall.total_cmp(&b.wall));
    let (min_wall, max_wall) = (runs[0].wall, runs[runs.len() - 1].wall);
    let n = runs.len();
    Repeated {
        median: runs.swap_remove(n / 2),
        min_wall,
        max_wall,
        runs: n,
    }
}

pub fn table(rows: &[Repeated]) -> String {
    let mut out = String::from(
        "| case | particles | steps | wall s per simulated s (median) | spread (min–max) | particle-steps/s | neighbours | assembly | solve | rest | mean iterations | peak MB |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let s = &r.median;
        let t = &s.times;
        let total = (t.neighbors + t.assembly + t.solve + t.rest).max(1e-12);
        let pct = |x: f64| format!("{:.0} %", 100.0 * x / total);
        out.push_str(&format!(
            "| {} | {} | {} | {:.2} | {:.2}–{:.2} ({} runs) | {:.3e} | {} | {} | {} | {} | {:.1} | {:.0} |\n",
            s.label,
            s.particles,
            s.steps,
            s.wall / s.simulated,
            r.min_wall / s.simulated,
            r.max_wall / s.simulated,
            r.runs,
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

/// One benchmark case: its label, case file, dimension and overrides.
struct Job {
    label: String,
    case: Case,
    dimension: usize,
}

/// Every case `repeat` times, round-robin (so the machine's load drifts over all cases alike),
/// reporting the median run of each. `overrides` apply to every case (e.g. a preconditioner).
/// With `case`, that case at each d₀; otherwise the dam break at each d₀ and the 3D tank.
pub fn run(
    case: Option<&Path>,
    d0s: &[f64],
    duration: f64,
    repeat: usize,
    overrides: &[config::Override],
) -> anyhow::Result<String> {
    let ladder = case.unwrap_or(Path::new("cases/dam_break_2d.yaml"));
    let mut jobs = Vec::new();
    for &d0 in d0s {
        let mut sets = overrides.to_vec();
        sets.push(config::parse_override(&format!("resolution.d0={d0}"))?);
        let case = config::load_case(ladder, &sets)?;
        jobs.push(Job {
            label: format!("{} d0={d0}", case.name),
            dimension: case.dimension,
            case,
        });
    }
    if case.is_none() {
        jobs.push(Job {
            label: "hydrostatic_3d".into(),
            case: config::load_case(Path::new("cases/hydrostatic_3d.yaml"), overrides)?,
            dimension: 3,
        });
    }
    let mut runs: Vec<Vec<Sample>> = jobs.iter().map(|_| Vec::new()).collect();
    for round in 0..repeat.max(1) {
        for (job, out) in jobs.iter().zip(runs.iter_mut()) {
            let s = match job.dimension {
                2 => measure::<2>(&job.label, &job.case, duration)?,
                _ => measure::<3>(&job.label, &job.case, duration)?,
            };
            eprintln!(
                "run {}: {}: {:.2} wall s per simulated s",
                round + 1,
                job.label,
                s.wall / s.simulated
            );
            out.push(s);
        }
    }
    let rows: Vec<Repeated> = runs.into_iter().map(median_of).collect();
    Ok(format!(
        "simulated {duration} s per run, {} threads, median of {} runs\n{}",
        rayon::current_num_threads(),
        repeat.max(1),
        table(&rows)
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(wall: f64) -> Sample {
        Sample {
            label: format!("{wall}"),
            particles: 1,
            steps: 1,
            simulated: 1.0,
            wall,
            times: PhaseTimes::default(),
            iterations: 0.0,
            peak_mb: 0.0,
        }
    }

    #[test]
    fn the_median_run_and_the_spread() {
        let r = median_of(vec![sample(3.0), sample(1.0), sample(7.0)]);
        assert_eq!(r.median.wall, 3.0);
        assert_eq!((r.min_wall, r.max_wall, r.runs), (1.0, 7.0, 3));
        assert_eq!(median_of(vec![sample(2.0)]).median.wall, 2.0);
    }
}
