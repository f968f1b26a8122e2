//! Command line (clap): `washout run|voxelize|simulate [--resume]|post|report|check|calibrate|study|bench` with global `--out`,
//! `--threads`, `--set PATH=VALUE`, `-v/-q`.

use clap::{Parser, Subcommand};
use std::ffi::OsString;
use std::path::PathBuf;

#[derive(Debug, Parser)]
#[command(
    name = "washout",
    version,
    about = "Stabilised ISPH for tsunami forces on bridge girders"
)]
pub struct Cli {
    /// Output root folder; stages write to DIR/<case>/<stage>/.
    #[arg(long, global = true, value_name = "DIR", default_value = "outputs")]
    pub out: PathBuf,
    /// Worker threads (default: all cores). Results are identical for a fixed count.
    #[arg(long, global = true, value_name = "N")]
    pub threads: Option<usize>,
    /// Override a case value by its YAML path, validated like the file, e.g. simulate.beta=0.8.
    #[arg(long = "set", global = true, value_name = "PATH=VALUE")]
    pub set: Vec<String>,
    /// More output (per-step solver lines).
    #[arg(short, long, global = true, conflicts_with = "quiet")]
    pub verbose: bool,
    /// Only errors.
    #[arg(short, long, global = true)]
    pub quiet: bool,
    #[command(subcommand)]
    pub command: Command,
}

impl Cli {
    /// Parses the command line (exiting with clap's message on an error). clap keeps only the
    /// values of a global option given after the subcommand when it is given on both sides
    /// (clap-rs/clap#1570): `washout --set A simulate F --set B` dropped A without a word, so
    /// every `--set` is read from the arguments themselves, in their order.
    pub fn from_args(args: impl IntoIterator<Item = OsString>) -> Self {
        let args: Vec<OsString> = args.into_iter().collect();
        let mut cli = Cli::parse_from(&args);
        cli.set = every_set(&args);
        cli
    }
}

/// The values of every `--set VALUE` and `--set=VALUE` before a `--`, in order.
fn every_set(args: &[OsString]) -> Vec<String> {
    let mut found = Vec::new();
    let mut it = args.iter().skip(1).map(|a| a.to_string_lossy());
    while let Some(a) = it.next() {
        if a == "--" {
            break;
        }
        if a == "--set" {
            found.extend(it.next().map(|v| v.into_owned()));
        } else if let Some(v) = a.strip_prefix("--set=") {
            found.push(v.to_owned());
        }
    }
    found
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run every out-of-date stage of a pipeline.
    Run {
        #[arg(default_value = "pipeline.yaml")]
        file: PathBuf,
    },
    /// Run the voxelize stage of one case file: wall particles, markers, surfaces, summary.
    Voxelize { file: PathBuf },
    /// Run the simulate stage of one case file.
    Simulate {
        file: PathBuf,
        /// Continue from the newest valid checkpoint of an interrupted run.
        #[arg(long)]
        resume: bool,
    },
    /// Run the post stage of one case: filtered forces, peaks, impulses, design comparison, verdict.
    Post { file: PathBuf },
    /// Run the report stage of one case: report.md and a self-contained report.html with plots.
    Report { file: PathBuf },
    /// Validate a pipeline or case file and print what it will cost, without running it.
    Check { file: PathBuf },
    /// Sweep the density-relaxation α on a still tank started from a jittered lattice.
    Calibrate {
        file: PathBuf,
        /// α values to try (comma-separated).
        #[arg(
            long,
            value_delimiter = ',',
            default_value = "0,0.01,0.02,0.05,0.1,0.2,0.5"
        )]
        alphas: Vec<f64>,
        /// Steps per run (default: the production number of steps of the case).
        #[arg(long)]
        steps: Option<u64>,
    },
    /// Run a case over a ladder of particle spacings: study.csv, study.png, grid convergence
    /// (GCI) and the spacing a target error or wall-time budget asks for; or, with --sweep,
    /// over the values of one parameter at one spacing.
    Study {
        file: PathBuf,
        /// Spacings d0 [m] (comma-separated; default: the case's d0 × ratio^k, k = rungs−1 … 0).
        /// With --sweep, at most one.
        #[arg(long, value_delimiter = ',')]
        d0: Vec<f64>,
        /// Refinement ratio between rungs (2 or 1.414; default 2).
        #[arg(long)]
        ratio: Option<f64>,
        /// Number of rungs of the default ladder (at least 3; default 3).
        #[arg(long)]
        rungs: Option<usize>,
        /// Sweep one case value instead of the spacing: PATH=v1,v2,… by its --set path, e.g.
        /// simulate.time_step.cfl=0.125,0.25,0.5 (sweep_<PATH>.csv and .png; no GCI).
        #[arg(long, value_name = "PATH=V1,V2,...")]
        sweep: Option<String>,
        /// Target relative error, e.g. 5%: the cheapest spacing predicted under it.
        #[arg(long)]
        target: Option<String>,
        /// Wall-time budget, e.g. 30m, 2h, 90s: the most accurate spacing predicted within it.
        #[arg(long)]
        budget: Option<String>,
    },
    /// Throughput benchmark on the dam break (wall time per simulated second, phases).
    Bench {
        /// Particle spacings d0 [m] to run.
        #[arg(long, value_delimiter = ',', default_value = "0.04,0.02,0.01,0.005")]
        d0: Vec<f64>,
        /// Simulated seconds per run.
        #[arg(long, default_value_t = 0.1)]
        duration: f64,
        /// Runs per case (round-robin); the table reports the median.
        #[arg(long, default_value_t = 3)]
        repeat: usize,
        /// A case to run at the d0 ladder instead of the dam break and the 3D still tank.
        #[arg(long)]
        case: Option<std::path::PathBuf>,
    },
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(args: &[&str]) -> Cli {
        Cli::from_args(args.iter().map(OsString::from))
    }

    #[test]
    fn every_set_is_kept_on_both_sides_of_the_subcommand() {
        let cli = parse(&[
            "washout",
            "--set",
            "simulate.beta=0.5",
            "check",
            "case.yaml",
            "--set=resolution.d0=0.04",
            "--set",
            "simulate.alpha=0.2",
        ]);
        assert_eq!(
            cli.set,
            [
                "simulate.beta=0.5",
                "resolution.d0=0.04",
                "simulate.alpha=0.2"
            ]
        );
        assert!(parse(&["washout", "check", "case.yaml"]).set.is_empty());
    }
}
