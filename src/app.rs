//! What each subcommand does; `main` only maps the error to an exit code.

use crate::cli::{Cli, Command};
use crate::config::{self, model::Case, ConfigError};
use crate::stages::{self, simulate, simulate::Resume};
use anyhow::Context;
use std::path::Path;

/// Exit code of an error: 2 invalid input (case or checkpoint), 3 numerical blow-up, 4 output
/// I/O, 130 interrupted by SIGINT/SIGTERM (after writing a checkpoint), 1 otherwise.
pub fn exit_code(e: &anyhow::Error) -> i32 {
    if e.downcast_ref::<crate::interrupt::Interrupted>().is_some() {
        crate::interrupt::EXIT_CODE
    } else if e.downcast_ref::<ConfigError>().is_some()
        || e.downcast_ref::<crate::scenario::SetupError>().is_some()
        || e.downcast_ref::<crate::io::checkpoint::CheckpointError>()
            .is_some()
    {
        2
    } else if e.downcast_ref::<crate::isph::BlowUpError>().is_some() {
        3
    } else if e.downcast_ref::<crate::io::IoError>().is_some() {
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

fn simulate_stage(case: &Case, out: &Path, cli: &Cli, resume: Resume) -> anyhow::Result<()> {
    let dir = stages::stage_dir(out, &case.name, "simulate");
    // Results are identical only for a fixed thread count, so it is an input of the stage.
    // When checkpoints are written does not change them, so it is not.
    let mut key = case.clone();
    key.simulate.checkpoint = Default::default();
    let threads = rayon::current_num_threads();
    let hash = stages::fnv1a(format!("{key:?}{}{threads}", env!("CARGO_PKG_VERSION")).as_bytes());
    if resume == Resume::IfPossible && stages::recorded_hash(&dir) == Some(hash) {
        if !cli.quiet {
            println!(
                "simulate: {} is up to date (inputs unchanged), skipped",
                dir.display()
            );
        }
        return Ok(());
    }
    stages::mark_started(&dir).map_err(|source| crate::io::IoError::Write {
        path: dir.clone(),
        source,
    })?;
    let opt = simulate::Options {
        progress: !cli.quiet,
        verbose: cli.verbose,
        resume,
        header: crate::io::checkpoint::Header::current(case.dimension, hash, threads),
        resume_command: resume_command(cli),
    };
    let s = match case.dimension {
        2 => simulate::run::<2>(case, &dir, &opt)?,
        _ => simulate::run::<3>(case, &dir, &opt)?,
    };
    let run = serde_json::json!({
        "case": case.path.display().to_string(),
        "steps": s.steps, "simulated_time": s.time, "wall_seconds": s.wall_seconds,
        "fluid_particles": s.fluid, "wall_particles": s.walls, "frames": s.frames,
        "mean_solver_iterations": s.mean_iterations, "unconverged_solves": s.unconverged_solves,
        "threads": rayon::current_num_threads(),
    });
    stages::mark_complete(&dir, hash, run)?;
    if !cli.quiet {
        println!(
            "simulate: {} fluid + {} wall particles, {} steps to t = {:.4} s in {:.1} s ({:.1} solver iterations per step), {} frames in {}",
            s.fluid, s.walls, s.steps, s.time, s.wall_seconds, s.mean_iterations, s.frames, dir.display()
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
                    config::model::StageName::Simulate => {
                        simulate_stage(&case, &cli.out, &cli, Resume::IfPossible)?
                    }
                }
            }
            Ok(())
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
        Command::Check { file } => {
            let case = if is_case_file(file) {
                config::load_case(file, &overrides)?
            } else {
                let p = config::load_pipeline(file)?;
                config::load_case(&p.case, &overrides)?
            };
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
            let case = config::load_case(file, &overrides)?;
            let text = match case.dimension {
                2 => crate::calibrate::run::<2>(&case, alphas, *steps)?,
                _ => crate::calibrate::run::<3>(&case, alphas, *steps)?,
            };
            println!("{text}");
            Ok(())
        }
        Command::Bench { d0, duration } => {
            println!("{}", crate::bench::run(d0, *duration)?);
            Ok(())
        }
    }
}
