//! The study's files under `outputs/<case>/study/`: one folder per point — a ladder rung
//! `d0_<value>/` or a sweep point `<parameter>_<value>/` — holding that point's `simulate/` and
//! (with girder forces) `post/` stages, and for the ladder
//!
//! - `study.csv`: per rung and quantity d₀, particles, steps, wall seconds, the value and its
//!   relative error against the case's reference (stages::study_quantities);
//! - `convergence.csv`: per quantity, the three finest rungs' grid convergence (study::gci);
//! - `recommendation.csv`: the fitted error and wall-time laws and the spacing the target or
//!   budget asks for (stages::study_recommendation, on study::recommend);
//! - `study.png`: value and error against wall time and particle count (stages::study_plot);
//!
//! for a sweep of parameter P, `sweep_<P>.csv` (the table of study.csv) and `sweep_<P>.png`
//! (value and error against P and wall time), and no grid convergence or recommendation: those
//! are estimates on the spacing alone, and the ladder's files stay as they were.

use super::study_plot::{plot, sweep_plot};
use super::study_quantities::Measure;
use super::study_recommendation::{recommendation, Requests};
use crate::io::{number, text_csv, write_atomic, IoError};
use crate::study::gci::{Triple, Verdict};
use crate::study::sweep::SPACING;
use std::path::{Path, PathBuf};

pub const STUDY_CSV: &str = "study.csv";
pub const CONVERGENCE_CSV: &str = "convergence.csv";
pub const RECOMMENDATION_CSV: &str = "recommendation.csv";
pub const STUDY_PNG: &str = "study.png";

/// The study folder of a case.
pub fn study_dir(out_root: &Path, case: &str) -> PathBuf {
    super::stage_dir(out_root, case, "study")
}

/// What a point of a study sets: a case value by its `--set` YAML path, and that value as
/// given (a ladder rung: `resolution.d0` and its spacing).
#[derive(Debug, Clone, PartialEq)]
pub struct Setting {
    pub parameter: String,
    pub value: String,
}

impl Setting {
    /// A rung of the spacing ladder.
    pub fn spacing(d0: f64) -> Self {
        Self {
            parameter: SPACING.to_owned(),
            value: format!("{d0}"),
        }
    }
}

/// The folder of a point (`d0_<v>` for a rung, `<parameter>_<v>` for a sweep point), and its
/// simulate and post stage folders.
pub fn point_dirs(study: &Path, setting: &Setting) -> (PathBuf, PathBuf, PathBuf) {
    let name = if setting.parameter == SPACING {
        format!("d0_{}", setting.value)
    } else {
        format!("{}_{}", setting.parameter, setting.value)
    };
    let point = study.join(name);
    (point.clone(), point.join("simulate"), point.join("post"))
}

/// The table and plot of a sweep over `parameter`.
pub fn sweep_files(parameter: &str) -> (String, String) {
    (
        format!("sweep_{parameter}.csv"),
        format!("sweep_{parameter}.png"),
    )
}

/// A point as measured: what it sets, its run (from the simulate stage's record) and
/// quantities; a run that blew up has no quantities, and its message.
#[derive(Debug, Clone, PartialEq)]
pub struct Rung {
    pub setting: Setting,
    pub d0: f64,
    pub particles: u64,
    pub steps: u64,
    pub wall_s: f64,
    pub measures: Vec<Measure>,
    pub blow_up: Option<String>,
}

/// What a complete simulate stage recorded of its run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunRecord {
    pub fluid: u64,
    pub walls: u64,
    pub steps: u64,
    pub wall_s: f64,
}

/// The run a complete simulate stage recorded in its stage.json.
pub fn recorded_run(sim_dir: &Path) -> Result<RunRecord, IoError> {
    let path = sim_dir.join("stage.json");
    let text = std::fs::read_to_string(&path).map_err(|source| IoError::Read {
        path: path.clone(),
        source,
    })?;
    let bad = |message: String| IoError::Parse {
        path: path.clone(),
        message,
    };
    let v: serde_json::Value = serde_json::from_str(&text).map_err(|e| bad(e.to_string()))?;
    let run = &v["run"];
    let int = |key: &str| {
        run[key]
            .as_u64()
            .ok_or_else(|| bad(format!("run.{key}: expected a whole number")))
    };
    let wall = run["wall_seconds"]
        .as_f64()
        .ok_or_else(|| bad("run.wall_seconds: expected a number".into()))?;
    Ok(RunRecord {
        fluid: int("fluid_particles")?,
        walls: int("wall_particles")?,
        steps: int("steps")?,
        wall_s: wall,
    })
}

const STUDY_COLUMNS: [&str; 12] = [
    "parameter",
    "setting",
    "d0",
    "particles",
    "steps",
    "wall_s",
    "quantity",
    "unit",
    "value",
    "error",
    "reference",
    "status",
];

/// Empty for a missing number.
fn cell(x: Option<f64>) -> String {
    x.map(number).unwrap_or_default()
}

/// study.csv (and a sweep's table): a row per point and quantity; a point that blew up has one
/// row, without quantity, and its message as the status.
pub fn study_csv(rungs: &[Rung]) -> String {
    let rows: Vec<Vec<String>> = rungs
        .iter()
        .flat_map(|r| {
            let run = [
                r.setting.parameter.clone(),
                r.setting.value.clone(),
                number(r.d0),
                r.particles.to_string(),
                r.steps.to_string(),
                number(r.wall_s),
            ];
            let row = |cells: [String; 5], status: String| {
                let mut row = run.to_vec();
                row.extend(cells);
                row.push(status);
                row
            };
            match &r.blow_up {
                // A cell of text CSV holds no comma.
                Some(message) => vec![row(Default::default(), message.replace(',', ";"))],
                None => r
                    .measures
                    .iter()
                    .map(|m| {
                        let cells = [
                            m.quantity.clone(),
                            m.unit.to_string(),
                            number(m.value),
                            cell(m.error),
                            m.reference.clone(),
                        ];
                        row(cells, "complete".into())
                    })
                    .collect(),
            }
        })
        .collect();
    text_csv(&STUDY_COLUMNS, &rows)
}

/// The quantities measured on every rung, in the order of the first that ran to the end.
pub(crate) fn quantities(rungs: &[Rung]) -> Vec<(String, &'static str)> {
    rungs
        .iter()
        .find(|r| r.blow_up.is_none())
        .map(|r| {
            r.measures
                .iter()
                .map(|m| (m.quantity.clone(), m.unit))
                .collect()
        })
        .unwrap_or_default()
}

/// The (d₀, measure) of `quantity` on each rung, coarse to fine.
pub(crate) fn series<'a>(rungs: &'a [Rung], quantity: &str) -> Vec<(f64, &'a Measure)> {
    rungs
        .iter()
        .filter_map(|r| {
            r.measures
                .iter()
                .find(|m| m.quantity == quantity)
                .map(|m| (r.d0, m))
        })
        .collect()
}

/// The grid convergence of `quantity` from the three finest rungs (rungs are coarse to fine).
pub fn convergence(rungs: &[Rung], quantity: &str) -> Option<Triple> {
    let s = series(rungs, quantity);
    let n = s.len();
    (n >= 3).then(|| Triple {
        h: [s[n - 1].0, s[n - 2].0, s[n - 3].0],
        phi: [s[n - 1].1.value, s[n - 2].1.value, s[n - 3].1.value],
    })
}

const CONVERGENCE_COLUMNS: [&str; 15] = [
    "quantity",
    "unit",
    "d0_1",
    "d0_2",
    "d0_3",
    "value_1",
    "value_2",
    "value_3",
    "verdict",
    "order",
    "extrapolated",
    "relative_error_21",
    "gci_fine",
    "band_low",
    "band_high",
];

/// convergence.csv: rung 1 the finest. A non-monotone quantity has its values and verdict and
/// empty estimate cells.
pub fn convergence_csv(rungs: &[Rung]) -> String {
    let mut rows = Vec::new();
    for (q, unit) in quantities(rungs) {
        let Some(t) = convergence(rungs, &q) else {
            continue;
        };
        let v = t.verdict();
        let mut row = vec![q, unit.to_string()];
        row.extend(t.h.iter().chain(&t.phi).map(|&x| number(x)));
        row.push(v.name().to_string());
        row.extend(match v {
            Verdict::Monotone(c) => {
                let band = c.gci_fine * t.phi[0].abs();
                [
                    c.order,
                    c.extrapolated,
                    c.relative_error,
                    c.gci_fine,
                    t.phi[0] - band,
                    t.phi[0] + band,
                ]
                .map(number)
            }
            _ => Default::default(),
        });
        rows.push(row);
    }
    text_csv(&CONVERGENCE_COLUMNS, &rows)
}

/// Write study.csv, convergence.csv, recommendation.csv and study.png into `dir`, atomically;
/// returns the recommendation's lines.
pub fn write(dir: &Path, rungs: &[Rung], requests: Requests) -> Result<Vec<String>, IoError> {
    write_atomic(&dir.join(STUDY_CSV), study_csv(rungs).as_bytes())?;
    write_atomic(
        &dir.join(CONVERGENCE_CSV),
        convergence_csv(rungs).as_bytes(),
    )?;
    let (csv, lines) = recommendation(rungs, requests);
    write_atomic(&dir.join(RECOMMENDATION_CSV), csv.as_bytes())?;
    let png = plot(rungs).map_err(|message| IoError::Encode {
        path: dir.join(STUDY_PNG),
        message,
    })?;
    write_atomic(&dir.join(STUDY_PNG), &png)?;
    Ok(lines)
}

/// Write a sweep's table and plot into `dir`, atomically; returns their names.
pub fn write_sweep(
    dir: &Path,
    parameter: &str,
    rungs: &[Rung],
) -> Result<(String, String), IoError> {
    let (csv, png) = sweep_files(parameter);
    write_atomic(&dir.join(&csv), study_csv(rungs).as_bytes())?;
    let image = sweep_plot(rungs, parameter).map_err(|message| IoError::Encode {
        path: dir.join(&png),
        message,
    })?;
    write_atomic(&dir.join(&png), &image)?;
    Ok((csv, png))
}

#[cfg(test)]
pub(crate) mod fixtures {
    use super::*;
    use crate::io::parse_text_csv;

    /// Rungs at d0 = 0.04, 0.02, 0.01 with values `value(d0)`, errors 3 d0^1.5 and wall times
    /// 2 d0^-2.5.
    pub fn rungs(value: impl Fn(f64) -> f64) -> Vec<Rung> {
        [0.04, 0.02, 0.01]
            .iter()
            .map(|&d0| Rung {
                setting: Setting::spacing(d0),
                d0,
                particles: (1.0 / (d0 * d0)) as u64,
                steps: 10,
                wall_s: 2.0 * d0.powf(-2.5),
                measures: vec![Measure {
                    quantity: "q".into(),
                    unit: "N/m",
                    value: value(d0),
                    error: Some(3.0 * d0.powf(1.5)),
                    reference: "exact".into(),
                }],
                blow_up: None,
            })
            .collect()
    }

    pub fn table(text: &str) -> Vec<std::collections::HashMap<String, String>> {
        let (h, rows) = parse_text_csv(text).unwrap();
        rows.into_iter()
            .map(|r| h.iter().cloned().zip(r).collect())
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::fixtures::{rungs, table};
    use super::*;

    #[test]
    fn a_monotone_ladder_gets_its_band_an_oscillating_one_only_its_values() {
        let mono = table(&convergence_csv(&rungs(|d| 10.0 + 40.0 * d * d)));
        let m = &mono[0];
        assert_eq!(m["verdict"], "monotone");
        let p: f64 = m["order"].parse().unwrap();
        let ext: f64 = m["extrapolated"].parse().unwrap();
        assert!((p - 2.0).abs() < 1e-9 && (ext - 10.0).abs() < 1e-9, "{m:?}");
        let (phi1, gci): (f64, f64) = (
            m["value_1"].parse().unwrap(),
            m["gci_fine"].parse().unwrap(),
        );
        let high: f64 = m["band_high"].parse().unwrap();
        assert!((high - phi1 * (1.0 + gci)).abs() < 1e-12);

        let osc = table(&convergence_csv(&rungs(
            |d| if d == 0.02 { 9.0 } else { 10.0 },
        )));
        let o = &osc[0];
        assert_eq!(o["verdict"], "not applicable (oscillatory)");
        assert_eq!(
            (o["value_1"].as_str(), o["value_2"].as_str()),
            ("10.0", "9.0")
        );
        for col in ["order", "extrapolated", "gci_fine", "band_low", "band_high"] {
            assert!(o[col].is_empty(), "{col}: {:?}", o[col]);
        }
    }

    /// A point that blew up is one row: its run and its message as the status (without the
    /// commas a cell of text CSV cannot hold), no quantity.
    #[test]
    fn a_blown_up_point_is_one_row_with_its_message() {
        let mut r = rungs(|d| d);
        r[1].measures.clear();
        r[1].blow_up = Some("blow-up at step 7 (t = 0.1 s): density error, too large".into());
        let t = table(&study_csv(&r));
        assert_eq!(t.len(), 3);
        assert_eq!(t[0]["status"], "complete");
        assert_eq!(t[1]["parameter"], "resolution.d0");
        assert_eq!(t[1]["setting"], "0.02");
        assert_eq!(
            t[1]["status"],
            "blow-up at step 7 (t = 0.1 s): density error; too large"
        );
        assert!(t[1]["quantity"].is_empty() && t[1]["value"].is_empty());
        assert_eq!(quantities(&r), vec![("q".to_string(), "N/m")]);
    }
}
