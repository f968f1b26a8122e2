//! The `study` command: the case at each point of the study (study::plan: a rung per spacing of
//! the ladder, or a value of a `--sweep`), each point its own simulate (and, with girder forces,
//! post) stage under `study/<point>/`, so an interrupted study resumes (a running point from its
//! checkpoint) and skips the points complete with the same inputs; then the study's tables,
//! plot and, for the ladder, grid convergence and recommendation (stages::study).

use super::ladder;
use super::plan::{self, Choice, Over, Point, StudyInputError};
use crate::cli::Cli;
use crate::config::{self, Override};
use crate::isph::BlowUpError;
use crate::stages::simulate::Resume;
use crate::stages::study::{self as files, Rung};
use crate::stages::study_blow_up::{self as blow_ups, BlowUp};
use crate::stages::study_quantities::{self as quantities, Kind};
use crate::stages::study_recommendation::Requests;
use std::path::Path;

/// The study's command-line options.
#[derive(Debug, Clone)]
pub struct Options {
    pub d0: Vec<f64>,
    pub ratio: Option<f64>,
    pub rungs: Option<usize>,
    pub target: Option<String>,
    pub budget: Option<String>,
    pub sweep: Option<String>,
}

pub fn run(file: &Path, overrides: &[Override], opt: &Options, cli: &Cli) -> anyhow::Result<()> {
    let case = config::load_case(file, overrides)?;
    let input = |m: String| StudyInputError(m);
    let choice = Choice {
        d0: &opt.d0,
        ratio: opt.ratio,
        rungs: opt.rungs,
        sweep: opt.sweep.as_deref(),
    };
    let (over, points) = plan::points(file, overrides, &case, &choice)?;
    let requests = Requests {
        target: opt
            .target
            .as_deref()
            .map(ladder::parse_target)
            .transpose()
            .map_err(input)?,
        budget: opt
            .budget
            .as_deref()
            .map(ladder::parse_budget)
            .transpose()
            .map_err(input)?,
    };
    if let Over::Sweep(s) = &over {
        if requests.target.is_some() || requests.budget.is_some() {
            return Err(input(format!(
                "--target and --budget ask for the spacing ladder's recommendation; it is not \
                 applicable to a sweep of {}",
                s.key
            ))
            .into());
        }
    }
    let kind = quantities::kind(&case).map_err(input)?;
    let dir = files::study_dir(&cli.out, &case.name);
    let mut rungs = Vec::new();
    for (k, point) in points.iter().enumerate() {
        if !cli.quiet {
            println!(
                "study: point {} of {}, {} = {} (d0 = {} m), in {}",
                k + 1,
                points.len(),
                point.setting.parameter,
                point.setting.value,
                point.case.resolution.d0,
                files::point_dirs(&dir, &point.setting).0.display()
            );
        }
        let keep_blow_ups = matches!(over, Over::Sweep(_));
        rungs.push(run_point(point, &kind, &dir, cli, keep_blow_ups)?);
    }
    match over {
        Over::Ladder => {
            let lines = files::write(&dir, &rungs, requests)?;
            if !cli.quiet {
                println!(
                    "study: {} rungs; {}, {}, {} and {} in {}",
                    rungs.len(),
                    files::STUDY_CSV,
                    files::CONVERGENCE_CSV,
                    files::RECOMMENDATION_CSV,
                    files::STUDY_PNG,
                    dir.display()
                );
                for l in lines {
                    println!("  {l}");
                }
            }
        }
        Over::Sweep(s) => {
            let (csv, png) = files::write_sweep(&dir, &s.key, &rungs)?;
            if !cli.quiet {
                println!(
                    "study: sweep of {} over {} values; {csv} and {png} in {}",
                    s.key,
                    rungs.len(),
                    dir.display()
                );
                println!(
                    "  grid convergence (GCI) and recommendation: not applicable to a sweep \
                     (they are estimated on the d0 ladder)"
                );
                for r in rungs.iter().filter(|r| r.blow_up.is_some()) {
                    println!(
                        "  {} = {}: {}",
                        r.setting.parameter,
                        r.setting.value,
                        r.blow_up.as_deref().unwrap_or_default()
                    );
                }
            }
        }
    }
    Ok(())
}

/// Run (or skip, when complete) one point's stages and measure it. With `keep_blow_ups` (a
/// sweep) a run that blows up is a result: recorded in the point's folder and returned as a
/// rung without quantities; otherwise (the ladder, whose estimates need every rung) it ends the
/// study.
fn run_point(
    point: &Point,
    kind: &Kind,
    dir: &Path,
    cli: &Cli,
    keep_blow_ups: bool,
) -> anyhow::Result<Rung> {
    let case = &point.case;
    let (folder, sim_dir, post_dir) = files::point_dirs(dir, &point.setting);
    let blown = |b: BlowUp| Rung {
        setting: point.setting.clone(),
        d0: case.resolution.d0,
        particles: b.particles,
        steps: b.step,
        wall_s: b.wall_s,
        measures: Vec::new(),
        blow_up: Some(b.message),
    };
    let hash = crate::app::simulate_hash(case, &cli.out)?;
    if let Some(b) = blow_ups::recorded(&folder, hash).filter(|_| keep_blow_ups) {
        if !cli.quiet {
            println!(
                "simulate: {} blew up before with the same inputs, skipped: {}",
                sim_dir.display(),
                b.message
            );
        }
        return Ok(blown(b));
    }
    let start = std::time::Instant::now();
    match crate::app::simulate_stage_in(case, &sim_dir, &cli.out, cli, Resume::IfPossible) {
        Ok(()) => blow_ups::clear(&folder)?,
        Err(e) if keep_blow_ups && e.downcast_ref::<BlowUpError>().is_some() => {
            let err = e.downcast_ref::<BlowUpError>().expect("checked above");
            let b = BlowUp {
                step: err.step,
                time: err.time,
                wall_s: start.elapsed().as_secs_f64(),
                particles: blow_ups::particles(&sim_dir)?,
                message: err.to_string(),
            };
            blow_ups::record(&folder, hash, &b)?;
            if !cli.quiet {
                println!("simulate: {}", b.message);
            }
            return Ok(blown(b));
        }
        Err(e) => return Err(e),
    }
    if matches!(kind, Kind::Forces { .. }) {
        crate::app::post_stage_in(case, &sim_dir, &post_dir, cli, false)?;
    }
    let run = files::recorded_run(&sim_dir)?;
    if let Some(f) = ladder::filled_fraction(case, run.fluid) {
        if (f - 1.0).abs() > ladder::FILL_TOLERANCE && !cli.quiet {
            println!(
                "  warning: d0 = {} m does not divide the fluid regions: {} particles hold \
                 {:.1} % of their volume, so this point has {:+.1} % water",
                case.resolution.d0,
                run.fluid,
                100.0 * f,
                100.0 * (f - 1.0)
            );
        }
    }
    Ok(Rung {
        setting: point.setting.clone(),
        d0: case.resolution.d0,
        particles: run.fluid + run.walls,
        steps: run.steps,
        wall_s: run.wall_s,
        measures: quantities::measure(case, kind, &sim_dir, &post_dir)?,
        blow_up: None,
    })
}
