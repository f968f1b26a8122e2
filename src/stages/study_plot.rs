//! The study's plots, a line per quantity (report::render_panels): `study.png`, value (over the
//! finest rung's) and error against log₁₀ wall time and log₁₀ particle count; a sweep's
//! `sweep_<P>.png`, value (over the last point's) and error against P and log₁₀ wall time.

use super::study::{quantities, Rung};
use super::study_quantities::Measure;
use super::study_recommendation::ladder;
use crate::report::{render_panels, Chart, Series};

const COLORS: [(u8, u8, u8); 6] = [
    (31, 119, 180),
    (214, 39, 40),
    (44, 160, 44),
    (148, 103, 189),
    (255, 127, 14),
    (23, 190, 207),
];

const VALUE_AXIS: &str = "value / finest rung's";
const ERROR_AXIS: &str = "error [%]";

/// A quantity's line in one panel: its index (for its colour), name and the points with a
/// finite value.
type Line = (usize, String, Vec<f64>, Vec<f64>);

/// The lines of `ys` (one per quantity) against `xs`, without the points that have no value
/// (a rung without an error), in ascending x (a sweep's wall times need not follow its
/// values); a quantity with no point has no line.
fn lines(quantities: &[(String, &str)], xs: &[f64], ys: &[Vec<f64>]) -> Vec<Line> {
    quantities
        .iter()
        .zip(ys)
        .enumerate()
        .filter_map(|(k, ((q, _), y))| {
            let mut points: Vec<(f64, f64)> = xs
                .iter()
                .zip(y)
                .filter(|(_, v)| v.is_finite())
                .map(|(&a, &b)| (a, b))
                .collect();
            points.sort_by(|a, b| a.0.total_cmp(&b.0));
            let (px, py): (Vec<f64>, Vec<f64>) = points.into_iter().unzip();
            (!px.is_empty()).then(|| (k, q.clone(), px, py))
        })
        .collect()
}

/// One panel of `lines`.
fn panel<'a>(lines: &'a [Line], x_label: &str, y_label: &str) -> Chart<'a> {
    Chart {
        title: format!("{y_label} against {x_label}"),
        x_label: x_label.to_string(),
        y_label: y_label.to_string(),
        series: lines
            .iter()
            .map(|(k, q, x, y)| {
                let (r, g, b) = COLORS[k % COLORS.len()];
                Series {
                    label: q.clone(),
                    x,
                    y,
                    color: plotters::style::RGBColor(r, g, b),
                    width: 2,
                }
            })
            .collect(),
        size: PANEL,
    }
}

/// The size of one panel; a study's plot is two panels across and two down.
const PANEL: (u32, u32) = (640, 400);

/// Per quantity, `f` of each rung's measure of it (NaN where the rung has none).
fn per_rung(
    rungs: &[Rung],
    quantities: &[(String, &str)],
    f: impl Fn(&Rung, &Measure) -> Option<f64>,
) -> Vec<Vec<f64>> {
    quantities
        .iter()
        .map(|(q, _)| {
            rungs
                .iter()
                .map(|r| {
                    r.measures
                        .iter()
                        .find(|m| &m.quantity == q)
                        .and_then(|m| f(r, m))
                        .unwrap_or(f64::NAN)
                })
                .collect()
        })
        .collect()
}

/// Each quantity's values over its value on the last rung that has one.
fn relative_values(rungs: &[Rung], quantities: &[(String, &str)]) -> Vec<Vec<f64>> {
    per_rung(rungs, quantities, |_, m| Some(m.value))
        .into_iter()
        .map(|v| {
            let last = v.iter().rev().find(|x| x.is_finite()).copied();
            v.iter().map(|x| x / last.unwrap_or(f64::NAN)).collect()
        })
        .collect()
}

/// Four panels: value and error (%) against the first abscissa (top), then the second.
fn panels(
    quantities: &[(String, &str)],
    values: (&[Vec<f64>], &str),
    errors: &[Vec<f64>],
    abscissas: [(&str, Vec<f64>); 2],
) -> Result<Vec<u8>, String> {
    let mut all = Vec::new();
    for (label, xs) in &abscissas {
        all.push((lines(quantities, xs, values.0), *label, values.1));
        all.push((lines(quantities, xs, errors), *label, ERROR_AXIS));
    }
    let charts: Vec<Chart> = all.iter().map(|(l, x, y)| panel(l, x, y)).collect();
    Ok(render_panels(&charts, 2)?.0.png)
}

fn log_wall(rungs: &[Rung]) -> Vec<f64> {
    rungs.iter().map(|r| r.wall_s.log10()).collect()
}

const LOG_WALL: &str = "log10 wall time [s]";

/// study.png: value (over the finest rung's) and error (%, the recommendation's basis) against
/// log₁₀ wall time and log₁₀ particles, a line per quantity.
pub fn plot(rungs: &[Rung]) -> Result<Vec<u8>, String> {
    let quantities = quantities(rungs);
    let values = relative_values(rungs, &quantities);
    let errors: Vec<Vec<f64>> = quantities
        .iter()
        .map(|(q, _)| {
            let (l, _) = ladder(rungs, q);
            rungs
                .iter()
                .map(|r| {
                    l.errors
                        .iter()
                        .find(|e| e.0 == r.d0)
                        .map_or(f64::NAN, |e| 100.0 * e.1)
                })
                .collect()
        })
        .collect();
    let particles = rungs.iter().map(|r| (r.particles as f64).log10()).collect();
    panels(
        &quantities,
        (&values, VALUE_AXIS),
        &errors,
        [(LOG_WALL, log_wall(rungs)), ("log10 particles", particles)],
    )
}

/// A sweep's plot: value (over the last point's) and error against the swept value (its
/// number, or the point's position 1, 2, … when a value is not a number) and log₁₀ wall time.
/// Points that blew up have no quantities: the abscissa's label names them.
pub fn sweep_plot(rungs: &[Rung], parameter: &str) -> Result<Vec<u8>, String> {
    let quantities = quantities(rungs);
    let values = relative_values(rungs, &quantities);
    let errors = per_rung(rungs, &quantities, |_, m| m.error.map(|e| 100.0 * e));
    let numbers: Option<Vec<f64>> = rungs
        .iter()
        .map(|r| r.setting.value.parse::<f64>().ok())
        .collect();
    let (mut label, xs) = match numbers {
        Some(x) => (parameter.to_string(), x),
        None => {
            let names: Vec<&str> = rungs.iter().map(|r| r.setting.value.as_str()).collect();
            (
                format!("{parameter} (point 1, 2, … = {})", names.join(", ")),
                (1..=rungs.len()).map(|k| k as f64).collect(),
            )
        }
    };
    let blown: Vec<&str> = rungs
        .iter()
        .filter(|r| r.blow_up.is_some())
        .map(|r| r.setting.value.as_str())
        .collect();
    if !blown.is_empty() {
        label.push_str(&format!(" (blew up at {})", blown.join(", ")));
    }
    let last = rungs
        .iter()
        .rev()
        .find(|r| r.blow_up.is_none())
        .map_or("-", |r| r.setting.value.as_str());
    let value_axis = format!("value / value at {last}");
    panels(
        &quantities,
        (&values, &value_axis),
        &errors,
        [(&label, xs), (LOG_WALL, log_wall(rungs))],
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stages::study::fixtures::rungs;

    /// A quantity without an error (girder forces that oscillate) is drawn in the value panels
    /// (left) only: a run of the bore study drew its missing errors as a line along the bottom
    /// of the error panels.
    #[test]
    fn a_quantity_without_errors_is_not_drawn_in_the_error_panels() {
        let mut r = rungs(|d| 10.0 + d);
        for (k, rung) in r.iter_mut().enumerate() {
            rung.measures.push(Measure {
                quantity: "no_error".into(),
                unit: "N/m",
                value: [1.0, 2.0, 1.5][k],
                error: None,
                reference: String::new(),
            });
        }
        let png = plot(&r).unwrap();
        let (w, h, rgb) = crate::report::plot::decode(&png).unwrap();
        assert_eq!((w, h), (2 * PANEL.0, 2 * PANEL.1));
        let columns = |c: (u8, u8, u8)| {
            let mut left = 0;
            let mut right = 0;
            for (i, p) in rgb.chunks(3).enumerate() {
                if p == [c.0, c.1, c.2] {
                    if (i as u32 % w) < PANEL.0 {
                        left += 1
                    } else {
                        right += 1
                    }
                }
            }
            (left, right)
        };
        let (with, without) = (columns(COLORS[0]), columns(COLORS[1]));
        assert!(with.0 > 100 && with.1 > 100, "{with:?}");
        // The legend's sample line of the right panels is absent too: only the left has it.
        assert!(without.0 > 100 && without.1 == 0, "{without:?}");
    }

    /// A sweep whose values are not numbers (a kernel) is drawn against the points' positions,
    /// and one whose every point blew up still gives its (empty) panels: neither may fail.
    #[test]
    fn sweeps_of_names_and_of_blow_ups_are_drawn() {
        let mut r = rungs(|d| 10.0 + d);
        for (rung, name) in r.iter_mut().zip(["wendland_c2", "cubic_spline", "other"]) {
            rung.setting = crate::stages::study::Setting {
                parameter: "resolution.kernel".into(),
                value: name.into(),
            };
        }
        r[2].measures.clear();
        r[2].blow_up = Some("blow-up at step 3".into());
        let (w, h, _) =
            crate::report::plot::decode(&sweep_plot(&r, "resolution.kernel").unwrap()).unwrap();
        assert_eq!((w, h), (2 * PANEL.0, 2 * PANEL.1));
        for rung in &mut r {
            rung.measures.clear();
            rung.blow_up = Some("blow-up".into());
        }
        assert!(sweep_plot(&r, "resolution.kernel").is_ok());
    }
}
