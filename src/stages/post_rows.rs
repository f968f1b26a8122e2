//! The rows of the post stage's tables: force and gauge peaks (`summary.csv`), the
//! design-code comparison (`design.csv`) and the verdict (`verdict.csv`,
//! `verdict_history.csv`).

use super::post::{config_error, settings, PostStageError};
use crate::config::model::{Case, DesignSpeed, GaugeKind};
use crate::design::{estimates, Girder};
use crate::io::{number, text_csv, CsvTable};
use crate::post::{extremes, verdict, Filtered, Loads, ModeVerdict, Peak, Summary};

pub const SUMMARY_COLUMNS: [&str; 11] = [
    "kind",
    "name",
    "component",
    "unit",
    "raw_peak",
    "raw_peak_time",
    "filtered_peak",
    "filtered_peak_time",
    "filtered_max",
    "filtered_min",
    "impulse",
];

pub const DESIGN_COLUMNS: [&str; 9] = [
    "body",
    "formula",
    "component",
    "speed",
    "estimate",
    "simulated_filtered_peak",
    "simulated_over_estimate",
    "unit",
    "note",
];

pub const VERDICT_COLUMNS: [&str; 6] = [
    "body",
    "mode",
    "min_safety_factor",
    "time_of_min",
    "first_below_one",
    "verdict",
];

/// The unit of a force or moment component (per metre of span in 2D).
pub fn force_unit(case: &Case, component: &str) -> &'static str {
    match (component.starts_with('M'), case.dimension) {
        (false, 2) => "N/m",
        (false, _) => "N",
        (true, 2) => "N m/m",
        (true, _) => "N m",
    }
}

/// The summary row of one force component.
pub fn force_rows(case: &Case, body: &str, component: &str, s: &Summary) -> Vec<String> {
    let mut row = vec![
        "force".to_string(),
        body.to_string(),
        component.to_string(),
        force_unit(case, component).to_string(),
    ];
    row.extend(
        [
            s.raw_peak,
            s.raw_peak_time,
            s.filtered_peak,
            s.filtered_peak_time,
            s.filtered_extremes.max.value,
            s.filtered_extremes.min.value,
            s.impulse,
        ]
        .map(number),
    );
    row
}

/// One gauge quantity's peak and its summary row.
#[derive(Debug, Clone)]
pub struct GaugePeak {
    pub name: String,
    pub component: &'static str,
    pub peak: Peak,
    pub row: Vec<String>,
}

/// The values of column `name`, or why there are none.
pub(crate) fn column(header: &[String], rows: &[Vec<f64>], name: &str) -> Result<Vec<f64>, String> {
    let i = header.iter().position(|h| h == name).ok_or_else(|| {
        format!(
            "no column {name:?} for the case's gauges (columns: {})",
            header.join(", ")
        )
    })?;
    Ok(rows.iter().map(|r| r[i]).collect())
}

/// The peak of each gauge of the case in gauges.csv: level and pressure (signed maximum),
/// speed |u| and horizontal velocity |u_x| (largest).
pub fn gauge_rows(
    case: &Case,
    header: &[String],
    rows: &[Vec<f64>],
) -> Result<Vec<GaugePeak>, String> {
    let t = column(header, rows, "t")?;
    let mut out = Vec::new();
    let mut push = |name: &str, component: &'static str, unit: &str, peak: Peak| {
        let mut row = vec![
            "gauge".into(),
            name.to_string(),
            component.into(),
            unit.into(),
        ];
        row.extend([number(peak.value), number(peak.time)]);
        row.extend((0..5).map(|_| String::new()));
        out.push(GaugePeak {
            name: name.to_string(),
            component,
            peak,
            row,
        });
    };
    for g in &case.output.gauges {
        let peak = |y: &[f64]| extremes(&t, y).map_err(|e| format!("gauge {}: {e}", g.name));
        match g.kind {
            GaugeKind::Level => push(
                &g.name,
                "level",
                "m",
                peak(&column(header, rows, &g.name)?)?.max,
            ),
            GaugeKind::Pressure | GaugeKind::WallPressure => push(
                &g.name,
                "pressure",
                "Pa",
                peak(&column(header, rows, &g.name)?)?.max,
            ),
            GaugeKind::Velocity => {
                let axes: &[&str] = if case.dimension == 2 {
                    &["x", "z"]
                } else {
                    &["x", "y", "z"]
                };
                let u = axes
                    .iter()
                    .map(|a| column(header, rows, &format!("{}_u{a}", g.name)))
                    .collect::<Result<Vec<_>, _>>()?;
                let speed: Vec<f64> = (0..t.len())
                    .map(|k| u.iter().map(|c| c[k] * c[k]).sum::<f64>().sqrt())
                    .collect();
                push(&g.name, "speed", "m/s", peak(&speed)?.max);
                push(&g.name, "ux", "m/s", peak(&u[0])?.abs);
            }
        }
    }
    Ok(out)
}

/// design.csv (with `post.design`): each estimate beside the filtered peak it estimates.
pub fn design_rows(
    case: &Case,
    bodies: &[&str],
    peaks: &[(String, String, Summary)],
    gauges: &[GaugePeak],
) -> Result<Option<String>, PostStageError> {
    let Some(d) = &settings(case)?.design else {
        return Ok(None);
    };
    let speed = match &d.speed {
        DesignSpeed::Value(v) => *v,
        DesignSpeed::Gauge(name) => gauges
            .iter()
            .find(|g| &g.name == name && g.component == "ux")
            .map_or(0.0, |g| g.peak.value),
    };
    let girder = Girder {
        width: d.width,
        depth: d.depth,
        span: d.span,
    };
    let list = estimates(&girder, case.fluid.density, case.fluid.gravity, speed)
        .map_err(|e| config_error(case, "post.design", e.to_string()))?;
    let mut rows = Vec::new();
    for &body in bodies {
        for e in &list {
            let Some((_, _, s)) = peaks.iter().find(|(b, c, _)| b == body && c == e.component)
            else {
                continue;
            };
            // Lift is compared by its upward maximum, the horizontal force by its |peak|.
            let simulated = if e.component == "Fz" {
                s.filtered_extremes.max.value
            } else {
                s.filtered_peak
            };
            rows.push(vec![
                body.to_string(),
                e.formula.to_string(),
                e.component.to_string(),
                number(speed),
                number(e.value),
                number(simulated),
                number(simulated / e.value),
                force_unit(case, e.component).to_string(),
                e.note.clone(),
            ]);
        }
    }
    Ok(Some(text_csv(&DESIGN_COLUMNS, &rows)))
}

/// The verdicts and, with `post.supports`, the text of verdict.csv and the history table.
pub struct VerdictTables {
    pub verdicts: Vec<(String, Vec<ModeVerdict>)>,
    pub files: Option<(String, CsvTable)>,
}

type BodySeries = (String, Vec<(String, Filtered)>);

/// The verdict of each judged body on its filtered forces.
pub fn verdict_tables(
    case: &Case,
    bodies: &[&str],
    filtered: &[BodySeries],
) -> Result<VerdictTables, PostStageError> {
    let Some(supports) = &settings(case)?.supports else {
        return Ok(VerdictTables {
            verdicts: Vec::new(),
            files: None,
        });
    };
    let mut verdicts = Vec::new();
    let mut t: &[f64] = &[];
    for (body, series) in filtered
        .iter()
        .filter(|(b, _)| bodies.contains(&b.as_str()))
    {
        let get = |c: &str| series.iter().find(|(n, _)| n == c).map(|(_, f)| f);
        let (Some(fx), Some(fz)) = (get("Fx"), get("Fz")) else {
            return Err(config_error(
                case,
                "post.supports",
                format!("body {body} has no Fx and Fz in forces.csv to judge"),
            ));
        };
        t = &fx.t;
        let loads = Loads {
            t,
            fx: &fx.values,
            fz: &fz.values,
            my: get("My").map(|f| f.values.as_slice()),
        };
        let v = verdict(supports, &loads)
            .map_err(|e| config_error(case, "post.supports", e.to_string()))?;
        verdicts.push((body.clone(), v));
    }
    let mut rows = Vec::new();
    let mut header = vec!["t".to_string()];
    for (body, modes) in &verdicts {
        for m in modes {
            header.push(format!("{body}_{}", m.mode.name()));
            rows.push(vec![
                body.clone(),
                m.mode.name().to_string(),
                number(m.min.value),
                number(m.min.time),
                m.first_below_one.map(number).unwrap_or_default(),
                if m.fails() { "fails" } else { "holds" }.to_string(),
            ]);
        }
    }
    let mut history = CsvTable::new(&header);
    for (k, &time) in t.iter().enumerate() {
        let mut row = vec![time];
        row.extend(
            verdicts
                .iter()
                .flat_map(|(_, m)| m.iter().map(move |v| v.safety[k])),
        );
        history.push_row(&row);
    }
    Ok(VerdictTables {
        verdicts,
        files: Some((text_csv(&VERDICT_COLUMNS, &rows), history)),
    })
}

pub const MOTION_COLUMNS: [&str; 7] = [
    "body",
    "max_displacement_m",
    "max_displacement_time",
    "max_rotation_rad",
    "max_rotation_time",
    "left_supports_at",
    "first_released",
];

/// motion.csv: one row per moving body (post::motion); empty cells where it never left.
pub fn motion_csv(motions: &[crate::post::Motion]) -> String {
    let rows: Vec<Vec<String>> = motions
        .iter()
        .map(|m| {
            vec![
                m.body.clone(),
                number(m.max_displacement),
                number(m.max_displacement_time),
                number(m.max_rotation),
                number(m.max_rotation_time),
                m.left_supports_at.map(number).unwrap_or_default(),
                m.first_released.clone().unwrap_or_default(),
            ]
        })
        .collect();
    text_csv(&MOTION_COLUMNS, &rows)
}
