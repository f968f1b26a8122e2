//! What each subcommand does; `main` only maps the error to an exit code.

use crate::cli::{Cli, Command};
use crate::config::{self, model::Case, ConfigError};
use crate::stages::{self, simulate, simulate::Resume, voxelize};
use anyhow::Context;
use std::path::Path;

/// Exit code of an error: 2 invalid input (case, mesh or checkpoint), 3 numerical blow-up,
/// 4 output I/O, 130 interrupted by SIGINT/SIGTERM (after writing a checkpoint), 1 otherwise.
pub fn exit_code(e: &anyhow::Error) -> i32 {
    use crate::stages::voxelize::VoxelizeError;
    let voxelize = e.downcast_ref::<VoxelizeError>();
    if e.downcast_ref::<crate::interrupt::Interrupted>().is_some() {
        crate::interrupt::EXIT_CODE
    } else if matches!(
        e.downcast_ref::<stages::post::PostStageError>(),
        Some(stages::post::PostStageError::Io(_))
    ) {
        4
    } else if e.downcast_ref::<ConfigError>().is_some()
        || e.downcast_ref::<stages::post::PostStageError>().is_some()
        || e.downcast_ref::<crate::scenario::SetupError>().is_some()
        || e.downcast_ref::<crate::study::plan::StudyInputError>()
            .is_some()
        || e.downcast_ref::<crate::io::checkpoint::CheckpointError>()
            .is_some()
        || matches!(voxelize, Some(VoxelizeError::Setup(_)))
    {
        2
    } else if e.downcast_ref::<crate::isph::BlowUpError>().is_some() {
        3
    } else if e.downcast_ref::<crate::io::IoError>().is_some()
        || matches!(voxelize, Some(VoxelizeError::Io(_)))
    {
        4
    } else {
        1
    }
}

/// The error and its causes on one line, `a: b: c`, leaving out a cause whose text the message
/// already includes (`ConfigError::Read` and `IoError` print their OS error and also expose
/// it as their source, which `{:#}` would print twice).
pub fn one_line(e: &anyhow::Error) -> String {
    let mut msg = e.to_string();
    for cause in e.chain().skip(1) {
        let c = cause.to_string();
        if !msg.contains(&c) {
            msg.push_str(": ");
            msg.push_str(&c);
        }
    }
    msg.replace('\n', " ")
}

/// A case file declares `dimension:` at top level; a pipeline file does not.
fn is_case_file(path: &Path) -> bool {
    std::fs::read_to_string(path)
        .map(|t| t.lines().any(|l| l.starts_with("dimension:")))
        .unwrap_or(false)
}

/// The case of a case file, or the case a pipeline file runs (`check` and `calibrate` take
/// either).
fn case_of(file: &Path, overrides: &[config::Override]) -> anyhow::Result<config::model::Case> {
    let path = if is_case_file(file) {
        file.to_path_buf()
    } else {
        config::load_pipeline(file)?.case
    };
    Ok(config::load_case(&path, overrides)?)
}

/// The command line that continues an interrupted run: the same arguments, with `--resume` for
/// `simulate` (`run` resumes by itself).
fn resume_command(cli: &Cli) -> String {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    if matches!(cli.command, Command::Simulate { resume: false, .. }) {
        args.push("--resume".into());
    }
    let quote = |a: String| {
        if a.is_empty() || a.contains(|c: char| c.is_whitespace() || "'\"$`\\".contains(c)) {
            format!("'{}'", a.replace('\'', "'\\''"))
        } else {
            a
        }
    };
    std::iter::once("washout".to_string())
        .chain(args.into_iter().map(quote))
        .collect::<Vec<_>>()
        .join(" ")
}

/// Whether a stage must run: not when its last complete run had the same input hash (unless
/// forced); when it must, its completion mark is removed first.
fn begin_stage(name: &str, dir: &Path, hash: u64, cli: &Cli, force: bool) -> anyhow::Result<bool> {
    if !force && stages::recorded_hash(dir) == Some(hash) {
        if !cli.quiet {
            println!(
                "{name}: {} is up to date (inputs unchanged), skipped",
                dir.display()
            );
        }
        return Ok(false);
    }
    stages::mark_started(dir).map_err(|source| crate::io::IoError::Write {
        path: dir.to_path_buf(),
        source,
    })?;
    Ok(true)
}

fn voxelize_stage(case: &Case, out: &Path, cli: &Cli, force: bool) -> anyhow::Result<()> {
    let dir = stages::stage_dir(out, &case.name, "voxelize");
    let hash = stages::handoff::voxelize_hash(case);
    if !begin_stage("voxelize", &dir, hash, cli, force)? {
        return Ok(());
    }
    let s = match case.dimension {
        2 => voxelize::run::<2>(case, &dir)?,
        _ => voxelize::run::<3>(case, &dir)?,
    };
    let run = serde_json::json!({"fluid_particles": s.fluid, "wall_particles": s.walls,
        "seconds": s.seconds, "warnings": s.warnings.len()});
    stages::mark_complete(&dir, hash, run)?;
    if !cli.quiet {
        println!(
            "voxelize: {} fluid + {} wall particles in {:.2} s, {} warnings, in {}",
            s.fluid,
            s.walls,
            s.seconds,
            s.warnings.len(),
            dir.display()
        );
        for w in &s.warnings {
            println!("  warning: {w}");
        }
    }
    Ok(())
}

fn simulate_stage(case: &Case, out: &Path, cli: &Cli, resume: Resume) -> anyhow::Result<()> {
    let dir = stages::stage_dir(out, &case.name, "simulate");
    simulate_stage_in(case, &dir, out, cli, resume)
}

/// The simulate stage's input hash of `case` and where its particles come from.
fn simulate_inputs(case: &Case, out: &Path) -> anyhow::Result<(u64, stages::handoff::Source)> {
    // Results are identical only for a fixed thread count, so it is an input of the stage.
    // When checkpoints are written does not change them, so it is not.
    let mut key = case.clone();
    key.simulate.checkpoint = Default::default();
    // Nor do the post and report settings.
    key.post = None;
    // The voxelize stage's particles, when used, are an input too (by their file's checksum).
    let threads = rayon::current_num_threads();
    let particles = stages::handoff::Source::find(case, out)?;
    let from_file = particles
        .checksum()
        .map(|c| format!("{c:016x}"))
        .unwrap_or_default();
    let hash = stages::fnv1a(
        format!("{key:?}{}{threads}{from_file}", env!("CARGO_PKG_VERSION")).as_bytes(),
    );
    Ok((hash, particles))
}

/// The input hash the simulate stage of `case` records (a study keys its blow-up records by it).
pub(crate) fn simulate_hash(case: &Case, out: &Path) -> anyhow::Result<u64> {
    Ok(simulate_inputs(case, out)?.0)
}

/// The simulate stage of `case` into `dir` (the voxelize stage's particles from `out`).
pub(crate) fn simulate_stage_in(
    case: &Case,
    dir: &Path,
    out: &Path,
    cli: &Cli,
    resume: Resume,
) -> anyhow::Result<()> {
    let (hash, particles) = simulate_inputs(case, out)?;
    if cli.verbose {
        println!("{}", particles.describe());
    }
    if !begin_stage("simulate", dir, hash, cli, resume != Resume::IfPossible)? {
        return Ok(());
    }
    let opt = simulate::Options {
        progress: !cli.quiet,
        verbose: cli.verbose,
        resume,
        header: crate::io::checkpoint::Header::current(
            case.dimension,
            hash,
            rayon::current_num_threads(),
        ),
        resume_command: resume_command(cli),
        particles,
    };
    let s = match case.dimension {
        2 => simulate::run::<2>(case, dir, &opt)?,
        _ => simulate::run::<3>(case, dir, &opt)?,
    };
    let run = serde_json::json!({
        "case": case.path.display().to_string(),
        "steps": s.steps, "simulated_time": s.time, "wall_seconds": s.wall_seconds,
        "fluid_particles": s.fluid, "wall_particles": s.walls, "frames": s.frames,
        "mean_solver_iterations": s.mean_iterations, "unconverged_solves": s.unconverged_solves,
        "threads": rayon::current_num_threads(),
        "peak_memory_mb": crate::bench::peak_mb(),
    });
    stages::mark_complete(dir, hash, run)?;
    if !cli.quiet {
        println!(
            "simulate: {} fluid + {} wall particles, {} steps to t = {:.4} s in {:.1} s ({:.1} solver iterations per step), {} frames in {}",
            s.fluid, s.walls, s.steps, s.time, s.wall_seconds, s.mean_iterations, s.frames, dir.display()
        );
    }
    Ok(())
}

fn post_stage(case: &Case, out: &Path, cli: &Cli, force: bool) -> anyhow::Result<()> {
    let sim_dir = stages::stage_dir(out, &case.name, "simulate");
    let dir = stages::stage_dir(out, &case.name, "post");
    post_stage_in(case, &sim_dir, &dir, cli, force)
}

/// The post stage of `case` from the simulate stage in `sim_dir` into `dir`.
pub(crate) fn post_stage_in(
    case: &Case,
    sim_dir: &Path,
    dir: &Path,
    cli: &Cli,
    force: bool,
) -> anyhow::Result<()> {
    let hash = stages::post::input_hash(case, sim_dir)?;
    if !begin_stage("post", dir, hash, cli, force)? {
        return Ok(());
    }
    let s = stages::post::run(case, sim_dir, dir)?;
    let fails: Vec<String> = s
        .verdicts
        .iter()
        .flat_map(|(b, modes)| {
            modes
                .iter()
                .filter(|m| m.fails())
                .map(move |m| format!("{b} {}", m.mode.name()))
        })
        .collect();
    let run = serde_json::json!({"bodies": s.bodies, "samples": s.samples,
        "sample_rate_hz": s.sample_rate, "design_cutoff_hz": s.design_cutoff,
        "verdict_fails": fails});
    stages::mark_complete(dir, hash, run)?;
    if !cli.quiet {
        let verdict = match (s.verdicts.is_empty(), fails.is_empty()) {
            (true, _) => String::new(),
            (false, true) => "; verdict: holds".into(),
            (false, false) => format!("; verdict: fails ({})", fails.join(", ")),
        };
        println!(
            "post: {} bodies ({}), {} samples filtered at {:.0} Hz with a {} Hz cutoff per pass{verdict}, in {}",
            s.bodies.len(),
            s.bodies.join(", "),
            s.samples,
            s.sample_rate,
            s.design_cutoff,
            dir.display()
        );
    }
    Ok(())
}

pub fn run(cli: Cli) -> anyhow::Result<()> {
    if let Some(n) = cli.threads {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
            .context("cannot start the thread pool")?;
    }
    let overrides = cli
        .set
        .iter()
        .map(|s| config::parse_override(s))
        .collect::<Result<Vec<_>, _>>()?;
    match &cli.command {
        Command::Run { file } => {
            let pipeline = config::load_pipeline(file)?;
            let case = config::load_case(&pipeline.case, &overrides)?;
            for stage in &pipeline.stages {
                match stage {
                    config::model::StageName::Voxelize => {
                        voxelize_stage(&case, &cli.out, &cli, false)?
                    }
                    config::model::StageName::Simulate => {
                        simulate_stage(&case, &cli.out, &cli, Resume::IfPossible)?
                    }
                    config::model::StageName::Post => post_stage(&case, &cli.out, &cli, false)?,
                    config::model::StageName::Report => report_stage(&case, &cli.out, &cli, false)?,
                }
            }
            Ok(())
        }
        Command::Voxelize { file } => {
            let case = config::load_case(file, &overrides)?;
            voxelize_stage(&case, &cli.out, &cli, true)
        }
        Command::Simulate { file, resume } => {
            let case = config::load_case(file, &overrides)?;
            let resume = if *resume {
                Resume::Required
            } else {
                Resume::Never
            };
            simulate_stage(&case, &cli.out, &cli, resume)
        }
        Command::Post { file } => {
            let case = config::load_case(file, &overrides)?;
            post_stage(&case, &cli.out, &cli, true)
        }
        Command::Report { file } => {
            let case = config::load_case(file, &overrides)?;
            report_stage(&case, &cli.out, &cli, true)
        }
        Command::Check { file } => {
            let case = case_of(file, &overrides)?;
            let text = match case.dimension {
                2 => crate::check::describe::<2>(&case)?,
                _ => crate::check::describe::<3>(&case)?,
            };
            println!("{text}");
            Ok(())
        }
        Command::Calibrate {
            file,
            alphas,
            steps,
        } => {
            let case = case_of(file, &overrides)?;
            let text = match case.dimension {
                2 => crate::calibrate::run::<2>(&case, alphas, *steps)?,
                _ => crate::calibrate::run::<3>(&case, alphas, *steps)?,
            };
            println!("{text}");
            Ok(())
        }
        Command::Study {
            file,
            d0,
            ratio,
            rungs,
            target,
            budget,
            sweep,
        } => {
            let opt = crate::study::run::Options {
                d0: d0.clone(),
                ratio: *ratio,
                rungs: *rungs,
                target: target.clone(),
                budget: budget.clone(),
                sweep: sweep.clone(),
            };
            crate::study::run::run(file, &overrides, &opt, &cli)
        }
        Command::Bench {
            d0,
            duration,
            repeat,
            case,
        } => {
            let case = case.as_deref();
            println!(
                "{}",
                crate::bench::run(case, d0, *duration, *repeat, &overrides)?
            );
            Ok(())
        }
    }
}

fn report_stage(case: &Case, out: &Path, cli: &Cli, force: bool) -> anyhow::Result<()> {
    let sim_dir = stages::stage_dir(out, &case.name, "simulate");
    let post_dir = stages::stage_dir(out, &case.name, "post");
    let dir = stages::stage_dir(out, &case.name, "report");
    let study_dir = stages::study::study_dir(out, &case.name);
    let hash = stages::report::input_hash(case, &sim_dir, &post_dir, &study_dir)?;
    if !begin_stage("report", &dir, hash, cli, force)? {
        return Ok(());
    }
    let plots = stages::report::run(case, &sim_dir, &post_dir, &study_dir, &dir)?;
    stages::mark_complete(&dir, hash, serde_json::json!({"plots": plots}))?;
    if !cli.quiet {
        println!(
            "report: {} and {} with {plots} plots, in {}",
            stages::report::MARKDOWN,
            stages::report::HTML,
            dir.display()
        );
    }
    Ok(())
}
