//! The tables of VALIDATION.md: dam-break surge-front error for β = 1, 0.8, 0 and both wall
//! models at a ladder of d₀, with wall times; hydrostatic metrics of both wall models.
//! Run: `cargo run --release --example validation_table -- [d0,d0,...]` from the repo root.

use std::path::Path;
use std::time::Instant;
use washout::analysis::{fit_hydrostatic, front_x, rms_relative_error};
use washout::config::{self, model::Case};
use washout::simulation::Simulation;

fn case(file: &str, sets: &[String]) -> Case {
    let o: Vec<_> = sets
        .iter()
        .map(|s| config::parse_override(s).unwrap())
        .collect();
    config::load_case(Path::new(file), &o).unwrap_or_else(|e| panic!("{e}"))
}

fn reference(name: &str, dimensional: bool) -> Vec<(f64, f64)> {
    let text = std::fs::read_to_string(Path::new("tests/data").join(name)).unwrap();
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .skip(1)
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.trim().parse().unwrap()).collect();
            if dimensional {
                (v[0] * (2.0 * 9.81f64).sqrt(), v[1])
            } else {
                (v[0], v[1])
            }
        })
        .collect()
}

fn main() {
    let d0s: Vec<f64> = std::env::args()
        .nth(1)
        .map(|a| a.split(',').map(|x| x.parse().unwrap()).collect())
        .unwrap_or(vec![0.04, 0.02]);
    let data = [
        (
            "K&O 1996",
            reference("koshizuka_oka_1996_dam_tip_dualsphysics_L1m.csv", true),
        ),
        (
            "M&M 2.25 in",
            reference(
                "martin_moyce_1952_surge_front_n2eq2_a2p25in_pysph.csv",
                false,
            ),
        ),
        (
            "M&M 1.125 in",
            reference(
                "martin_moyce_1952_surge_front_n2eq2_a1p125in_pysph.csv",
                false,
            ),
        ),
        (
            "M&M Lethe",
            reference("martin_moyce_1952_surge_front_n2eq2_lethe.csv", false),
        ),
    ];
    println!(
        "| boundary | β | d0 [m] | particles | steps | wall s | {} |",
        data.iter().map(|d| d.0).collect::<Vec<_>>().join(" | ")
    );
    println!("|---|---|---|---|---|---|{}", "---|".repeat(data.len()));
    for boundary in ["virtual_marker", "dummy"] {
        for beta in [1.0, 0.8, 0.0] {
            for &d0 in &d0s {
                let c = case(
                    "cases/dam_break_2d.yaml",
                    &[
                        format!("resolution.d0={d0}"),
                        format!("simulate.beta={beta}"),
                        format!("simulate.boundary={boundary}"),
                    ],
                );
                let mut sim = Simulation::<2>::new(&c).unwrap();
                let start = Instant::now();
                let mut h = vec![(0.0, front_x(&sim))];
                let mut note = String::new();
                while sim.state.time * (2.0f64 * 9.81).sqrt() < 3.05 {
                    if let Err(e) = sim.step() {
                        note = format!(" (stopped: {})", e.quantity);
                        break;
                    }
                    h.push((sim.state.time * (2.0f64 * 9.81).sqrt(), front_x(&sim)));
                }
                let errs: Vec<String> = data
                    .iter()
                    .map(|d| format!("{:.1} %", 100.0 * rms_relative_error(&h, &d.1, 3.0)))
                    .collect();
                println!(
                    "| {boundary} | {beta} | {d0} | {} | {} | {:.1}{note} | {} |",
                    sim.state.fluid.len() + sim.state.walls.len(),
                    sim.state.step,
                    start.elapsed().as_secs_f64(),
                    errs.join(" | ")
                );
            }
        }
    }
    println!("\n| boundary | steps | slope/ρg | zero level − surface [d0] | max speed/√(gH) | fluid inside walls |\n|---|---|---|---|---|---|");
    for boundary in ["virtual_marker", "dummy"] {
        let c = case(
            "cases/hydrostatic_2d.yaml",
            &[format!("simulate.boundary={boundary}")],
        );
        let mut sim = Simulation::<2>::new(&c).unwrap();
        let mut note = String::new();
        for _ in 0..1000 {
            if let Err(e) = sim.step() {
                note = format!(" (stopped at step {}: {})", e.step, e.quantity);
                break;
            }
        }
        let fit = fit_hydrostatic(&sim, 9.81);
        let u = sim.state.fluid.max_speed();
        let inside = sim
            .state
            .fluid
            .pos
            .iter()
            .filter(|x| sim.solids.distance(x).is_some_and(|(s, _, _)| s < 0.0))
            .count();
        println!(
            "| {boundary} | {}{note} | {:.4} | {:+.3} | {:.2e} | {inside} |",
            sim.state.step,
            fit.slope_ratio,
            (fit.zero_level - fit.surface) / sim.par.d0,
            u / (9.81f64 * fit.surface).sqrt()
        );
    }
}
