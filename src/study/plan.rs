//! What a study runs: the spacing ladder (a rung per d₀) or a sweep of one parameter at one
//! spacing (a point per value), each point the case with the user's `--set` and then its own
//! overrides. Every point's case is loaded before the first runs, so a bad sweep value is
//! refused (naming the key) without running anything.

use super::ladder;
use super::sweep::{self, Sweep, SPACING};
use crate::config::{self, model::Case, ConfigError, Override};
use crate::stages::study::Setting;
use std::path::Path;

/// A study that cannot start: its options or the case (the message says which and what is
/// expected). Exit code 2, like other invalid input.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct StudyInputError(pub String);

/// What the study runs over.
#[derive(Debug, Clone, PartialEq)]
pub enum Over {
    /// The spacing ladder, coarse to fine.
    Ladder,
    /// One parameter's values.
    Sweep(Sweep),
}

/// One point of a study: what it sets and its case.
#[derive(Debug, Clone)]
pub struct Point {
    pub setting: Setting,
    pub case: Case,
}

/// The study's options that choose its points.
#[derive(Debug, Clone, Default)]
pub struct Choice<'a> {
    pub d0: &'a [f64],
    pub ratio: Option<f64>,
    pub rungs: Option<usize>,
    pub sweep: Option<&'a str>,
}

/// What `choice` runs over, and its points with their cases.
pub fn points(
    file: &Path,
    overrides: &[Override],
    case: &Case,
    choice: &Choice,
) -> anyhow::Result<(Over, Vec<Point>)> {
    let input = |m: String| StudyInputError(m);
    let Some(text) = choice.sweep else {
        let spacings = ladder::spacings(
            case.resolution.d0,
            choice.d0,
            choice.ratio.unwrap_or(2.0),
            choice.rungs.unwrap_or(3),
        )
        .map_err(input)?;
        let mut out = Vec::new();
        for d0 in spacings {
            let set = config::parse_override(&format!("{SPACING}={d0}"))?;
            out.push(Point {
                setting: Setting::spacing(d0),
                case: load(file, overrides, &[set])?,
            });
        }
        return Ok((Over::Ladder, out));
    };
    let s = sweep::parse(text).map_err(input)?;
    if choice.ratio.is_some() || choice.rungs.is_some() || choice.d0.len() > 1 {
        return Err(input(format!(
            "--sweep {text}: a sweep runs at one spacing (the case's d0, or one --d0); \
             --ratio, --rungs and a list of --d0 are for the ladder"
        ))
        .into());
    }
    let spacing = choice
        .d0
        .first()
        .map(|d0| config::parse_override(&format!("{SPACING}={d0}")))
        .transpose()?;
    let mut out = Vec::new();
    for value in &s.values {
        let assignment = s.assignment(value);
        let refused = |e| sweep_error(text, &assignment, e);
        let set = config::parse_override(&assignment).map_err(refused)?;
        let sets: Vec<Override> = spacing.iter().cloned().chain([set]).collect();
        let case = load(file, overrides, &sets).map_err(refused)?;
        out.push(Point {
            setting: Setting {
                parameter: s.key.clone(),
                value: value.clone(),
            },
            case,
        });
    }
    Ok((Over::Sweep(s), out))
}

/// The case with the user's overrides and then the point's.
fn load(file: &Path, overrides: &[Override], own: &[Override]) -> Result<Case, ConfigError> {
    let sets: Vec<Override> = overrides.iter().chain(own).cloned().collect();
    config::load_case(file, &sets)
}

/// A sweep value the case refuses, named as the sweep: the configuration's message names the
/// key and what it expects, after the value's `--set`, which the user did not write.
fn sweep_error(text: &str, assignment: &str, e: ConfigError) -> StudyInputError {
    let message = e.to_string();
    let message = message.replacen(&format!("--set {assignment}: "), "", 1);
    StudyInputError(format!("--sweep {text}: {message}"))
}
