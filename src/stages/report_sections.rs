//! The sections of the report: provenance, force histories and their summary, lift against
//! horizontal force, gauges, the design-code comparison, the verdict and the case file.

use super::post_rows::SUMMARY_COLUMNS;
use super::report::{Inputs, TextTable};
use crate::config::model::{Case, GaugeKind};
use crate::report::{render, Block, Chart, Document, Series};
use plotters::style::RGBColor;

const RAW_X: RGBColor = RGBColor(150, 175, 235);
const FILTERED_X: RGBColor = RGBColor(0, 60, 200);
const RAW_Z: RGBColor = RGBColor(245, 185, 135);
const FILTERED_Z: RGBColor = RGBColor(200, 70, 0);
pub(super) const PALETTE: [RGBColor; 4] = [
    RGBColor(0, 60, 200),
    RGBColor(200, 70, 0),
    RGBColor(0, 140, 60),
    RGBColor(120, 0, 160),
];

/// A number cell with 4 significant digits (`∞` for +∞, the text itself if not a number).
pub fn sig(cell: &str) -> String {
    match cell.parse::<f64>() {
        Ok(x) if x == f64::INFINITY => "∞".into(),
        Ok(x) if x.fract() == 0.0 && x.abs() < 1e9 => format!("{x:.0}"),
        Ok(x) if (1e-3..1e5).contains(&x.abs()) => {
            let digits = (3 - x.abs().log10().floor() as i32).max(0) as usize;
            format!("{x:.digits$}")
        }
        Ok(x) => format!("{x:.3e}"),
        Err(_) => cell.to_string(),
    }
}

fn json_text(v: &serde_json::Value, path: &[&str]) -> String {
    let mut v = v;
    for key in path {
        v = &v[*key];
    }
    match v {
        serde_json::Value::String(s) => s.clone(),
        serde_json::Value::Null => "—".into(),
        other => sig(&other.to_string()),
    }
}

fn row(key: &str, value: String) -> Vec<String> {
    vec![key.to_string(), value]
}

pub fn provenance(doc: &mut Document, case: &Case, inputs: &Inputs) {
    let post = case.post.as_ref();
    let (s, p) = (&inputs.simulate, &inputs.post);
    if !case.description.is_empty() {
        doc.push(Block::Paragraph(case.description.clone()));
    }
    doc.push(Block::Heading(1, "Provenance".into()));
    let r = &case.resolution;
    doc.push(Block::Table {
        header: vec!["".into(), "value".into()],
        rows: vec![
            row("case file", case.path.display().to_string()),
            row("dimension", format!("{}D", case.dimension)),
            row(
                "resolution",
                format!("d0 = {} m, h/d0 = {}, {:?} kernel", r.d0, r.h_over_d0, r.kernel),
            ),
            row("simulate input hash", json_text(s, &["input_hash"])),
            row("simulate code version", json_text(s, &["code_version"])),
            row("report code version", env!("CARGO_PKG_VERSION").into()),
            row("simulate wall time [s]", json_text(s, &["run", "wall_seconds"])),
            row("steps", json_text(s, &["run", "steps"])),
            row("simulated time [s]", json_text(s, &["run", "simulated_time"])),
            row("threads", json_text(s, &["run", "threads"])),
            row("post input hash", json_text(p, &["input_hash"])),
            row(
                "force filter",
                post.map_or_else(String::new, |q| {
                    format!(
                        "Butterworth order {}, {} Hz per pass (−3 dB per pass, −6 dB after the forward–backward pass), at {} Hz after resampling",
                        q.order,
                        q.cutoff_hz,
                        json_text(p, &["run", "sample_rate_hz"])
                    )
                }),
            ),
        ],
    });
}

/// A whole table, numbers to 4 digits.
pub(super) fn formatted((h, rows): &TextTable) -> Block {
    Block::Table {
        header: h.iter().map(|c| c.replace('_', " ")).collect(),
        rows: rows
            .iter()
            .map(|r| r.iter().map(|c| sig(c)).collect())
            .collect(),
    }
}

/// The rows of `table` whose first column is `kind`, numbers to 4 digits, without `kind`.
fn rows_of(table: &TextTable, kind: &str, keep: &[&str]) -> Block {
    let (h, rows) = table;
    let idx: Vec<usize> = keep
        .iter()
        .filter_map(|k| h.iter().position(|c| c == k))
        .collect();
    Block::Table {
        header: idx.iter().map(|&i| h[i].replace('_', " ")).collect(),
        rows: rows
            .iter()
            .filter(|r| r[0] == kind)
            .map(|r| idx.iter().map(|&i| sig(&r[i])).collect())
            .collect(),
    }
}

fn column(header: &[String], rows: &[Vec<f64>], name: &str) -> Option<Vec<f64>> {
    super::post_rows::column(header, rows, name).ok()
}

pub(super) fn image(
    doc: &mut Document,
    file: String,
    alt: String,
    chart: &Chart,
) -> Result<(), String> {
    let plot = render(chart)?;
    doc.push(Block::Image {
        file,
        alt,
        png: plot.png,
    });
    Ok(())
}

fn judged<'a>(case: &Case, inputs: &'a Inputs) -> Vec<&'a str> {
    let body = case.post.as_ref().and_then(|p| p.body.as_deref());
    inputs
        .raw
        .bodies
        .iter()
        .map(|b| b.name.as_str())
        .filter(|b| body.is_none_or(|x| x == *b))
        .collect()
}

pub fn forces(doc: &mut Document, case: &Case, inputs: &Inputs) -> Result<(), String> {
    let unit = if case.dimension == 2 { "N/m" } else { "N" };
    doc.push(Block::Heading(1, "Forces".into()));
    doc.push(Block::Paragraph(format!(
        "F_x is horizontal (the flow runs along +x), F_z vertical (lift, positive up); in {unit}. \
         Raw: the simulate stage's samples; filtered: resampled to a uniform grid and low-pass \
         filtered forward and backward (zero phase). Peaks are of |F|; the impulse is ∫F dt on \
         the raw samples."
    )));
    let t = &inputs.raw.t;
    for ((body, fh, fr), b) in inputs.filtered.iter().zip(&inputs.raw.bodies) {
        let ft = column(fh, fr, "t").unwrap_or_default();
        let mut series = Vec::new();
        let filtered: Vec<(String, Vec<f64>)> = ["Fx", "Fz"]
            .iter()
            .filter_map(|c| column(fh, fr, c).map(|v| (c.to_string(), v)))
            .collect();
        let pairs = ["Fx", "Fz"]
            .iter()
            .zip([(RAW_X, FILTERED_X), (RAW_Z, FILTERED_Z)]);
        // Raw lines first, so the filtered ones are drawn over them.
        for (c, (raw_color, _)) in pairs.clone() {
            if let Some(raw) = b.get(c) {
                series.push(Series {
                    label: format!("{c} raw"),
                    x: t,
                    y: raw,
                    color: raw_color,
                    width: 1,
                });
            }
        }
        for (c, (_, color)) in pairs {
            if let Some((_, f)) = filtered.iter().find(|(n, _)| n == c) {
                series.push(Series {
                    label: format!("{c} filtered"),
                    x: &ft,
                    y: f,
                    color,
                    width: 2,
                });
            }
        }
        let chart = Chart {
            title: format!("{body}: force history"),
            x_label: "t [s]".into(),
            y_label: format!("F [{unit}]"),
            series,
            size: crate::report::plot::SIZE,
        };
        image(
            doc,
            format!("forces_{body}.png"),
            format!("{body}: F_x and F_z, raw and filtered"),
            &chart,
        )?;
    }
    doc.push(Block::Heading(2, "Peaks and impulses".into()));
    doc.push(rows_of(&inputs.summary, "force", &SUMMARY_COLUMNS[1..]));
    doc.push(Block::Heading(1, "Lift against horizontal force".into()));
    for body in judged(case, inputs) {
        let Some((_, fh, fr)) = inputs.filtered.iter().find(|(b, _, _)| b == body) else {
            continue;
        };
        let (Some(fx), Some(fz)) = (column(fh, fr, "Fx"), column(fh, fr, "Fz")) else {
            continue;
        };
        let chart = Chart {
            title: format!("{body}: lift against horizontal force (filtered)"),
            x_label: format!("F_x [{unit}]"),
            y_label: format!("F_z [{unit}]"),
            series: vec![Series {
                label: "filtered".into(),
                x: &fx,
                y: &fz,
                color: FILTERED_X,
                width: 2,
            }],
            size: crate::report::plot::SIZE,
        };
        image(
            doc,
            format!("lift_{body}.png"),
            format!("{body}: F_z against F_x"),
            &chart,
        )?;
    }
    Ok(())
}

pub fn gauges(doc: &mut Document, case: &Case, inputs: &Inputs) -> Result<(), String> {
    doc.push(Block::Heading(1, "Gauges".into()));
    let (h, r) = &inputs.gauges;
    let t = column(h, r, "t").unwrap_or_default();
    let levels: Vec<(String, Vec<f64>)> = case
        .output
        .gauges
        .iter()
        .filter(|g| g.kind == GaugeKind::Level)
        .filter_map(|g| column(h, r, &g.name).map(|v| (g.name.clone(), v)))
        .collect();
    if levels.is_empty() {
        doc.push(Block::Paragraph(
            "The case has no water-level gauge.".into(),
        ));
    } else {
        let series = levels
            .iter()
            .zip(PALETTE.iter().cycle())
            .map(|((name, v), &color)| Series {
                label: name.clone(),
                x: &t,
                y: v,
                color,
                width: 2,
            })
            .collect();
        let chart = Chart {
            title: "Water level at the gauges".into(),
            x_label: "t [s]".into(),
            y_label: "level [m]".into(),
            series,
            size: crate::report::plot::SIZE,
        };
        image(
            doc,
            "levels.png".into(),
            "water level at the gauges".into(),
            &chart,
        )?;
    }
    doc.push(rows_of(
        &inputs.summary,
        "gauge",
        &["name", "component", "unit", "raw_peak", "raw_peak_time"],
    ));
    Ok(())
}

/// The study's grid convergence: per quantity (the girder's peak forces and impulse, a front, a
/// pressure) the finest rung's value with its GCI band, or "not applicable" with the three values
/// when they are not monotone (Celik et al. 2008; `washout study`).
pub fn convergence(doc: &mut Document, case: &Case, inputs: &Inputs) {
    if let Some(table) = &inputs.convergence {
        for block in convergence_blocks(table, case.resolution.d0) {
            doc.push(block);
        }
    }
}

/// The section's heading, paragraph and table from convergence.csv; `d0` is the spacing of the
/// run the rest of the report shows.
fn convergence_blocks((h, rows): &TextTable, d0: f64) -> [Block; 3] {
    // A cell by column name ("" if the column is missing).
    let cell = |r: &[String], name: &str| -> String {
        h.iter()
            .position(|c| c == name)
            .and_then(|i| r.get(i).cloned())
            .unwrap_or_default()
    };
    let three = |r: &[String], name: &str| {
        let v: Vec<String> = (1..=3)
            .map(|k| sig(&cell(r, &format!("{name}_{k}"))))
            .collect();
        v.join(", ")
    };
    let heading = Block::Heading(1, "Grid convergence".into());
    let text = Block::Paragraph(format!(
        "From `washout study` (study/convergence.csv): the three finest rungs of the d0 ladder, \
         observed order p, and the fine-grid convergence index GCI = 1.25 |φ1 − φ2| / \
         ((r^p − 1) |φ1|) (Roache 1998; Celik et al. 2008, J. Fluids Eng. 130, 078001). When \
         the three values are not monotone no band is given. The forces above are from this \
         run, at d0 = {d0} m."
    ));
    let table_rows = rows
        .iter()
        .map(|r| {
            let verdict = cell(r, "verdict");
            let band = if verdict == "monotone" {
                let pct = cell(r, "gci_fine")
                    .parse::<f64>()
                    .map_or(String::new(), |g| sig(&(100.0 * g).to_string()));
                format!(
                    "{} to {} (± {pct} %, p = {})",
                    sig(&cell(r, "band_low")),
                    sig(&cell(r, "band_high")),
                    sig(&cell(r, "order"))
                )
            } else {
                format!("{verdict} (values {})", three(r, "value"))
            };
            vec![
                cell(r, "quantity"),
                cell(r, "unit"),
                three(r, "d0"),
                sig(&cell(r, "value_1")),
                band,
            ]
        })
        .collect();
    let table = Block::Table {
        header: [
            "quantity",
            "unit",
            "d0 (fine to coarse)",
            "finest value",
            "GCI band",
        ]
        .map(String::from)
        .to_vec(),
        rows: table_rows,
    };
    [heading, text, table]
}

pub fn design(doc: &mut Document, inputs: &Inputs) {
    let Some(table) = &inputs.design else {
        return;
    };
    doc.push(Block::Heading(1, "Design-code comparison".into()));
    doc.push(Block::Paragraph(
        "Order-of-magnitude cross-checks, not validation targets: the JRA drag coefficient is \
         derived from the specification's wind-load table, not quoted; FEMA P-646's formulas are \
         for buildings and are applied to the girder as the notes say. The simulated value is \
         the filtered peak (|F_x|, or the largest upward F_z)."
            .into(),
    ));
    doc.push(formatted(table));
}

pub fn verdict(doc: &mut Document, case: &Case, inputs: &Inputs) {
    let Some(table) = &inputs.verdict else {
        return;
    };
    doc.push(Block::Heading(1, "Wash-out verdict".into()));
    if let Some(s) = case.post.as_ref().and_then(|p| p.supports.as_ref()) {
        doc.push(Block::Paragraph(format!(
            "Safety factor = resistance / action on the filtered forces: sliding μ (W − F_z) + \
             anchors against |F_x| (μ = {}, anchors {}, W = {:.4}); uplift W against F_z; \
             overturning about the leeward edge, W a_W (a_W = {} m) against M_y + h F_x + a F_z \
             (h = {} m, a = {} m). Below 1 the girder leaves its bearings.",
            s.friction, s.anchor_capacity, s.weight, s.weight_arm, s.centre_height, s.centre_arm
        )));
    }
    let (h, rows) = table;
    let col = |name: &str| h.iter().position(|c| c == name);
    let (Some(b), Some(m), Some(first)) = (col("body"), col("mode"), col("first_below_one")) else {
        return;
    };
    let failing: Vec<String> = rows
        .iter()
        .filter(|r| !r[first].is_empty())
        .map(|r| format!("{} by {} at t = {} s", r[b], r[m], sig(&r[first])))
        .collect();
    doc.push(Block::Paragraph(if failing.is_empty() {
        "Verdict: the girder holds (every safety factor stays at or above 1).".into()
    } else {
        format!("Verdict: washed out — {}.", failing.join("; "))
    }));
    doc.push(formatted(table));
}

pub fn case_file(doc: &mut Document, case: &Case, inputs: &Inputs) {
    doc.push(Block::Heading(1, "Inputs".into()));
    doc.push(Block::Paragraph(format!(
        "The case file {}:",
        case.path.display()
    )));
    doc.push(Block::Code(inputs.case_text.clone()));
}

#[cfg(test)]
mod tests {
    use super::{convergence_blocks, sig, Block};
    use crate::stages::study::{convergence_csv, Rung, Setting};
    use crate::stages::study_quantities::Measure;

    /// A study's convergence.csv of two quantities on d0 = 0.04, 0.02, 0.01: F_x = 100 + 4·10⁴
    /// d0² (monotone, p = 2) and F_z alternating 50, 60, 50.
    fn study_table() -> super::TextTable {
        let rungs: Vec<Rung> = [0.04, 0.02, 0.01]
            .iter()
            .map(|&d0: &f64| Rung {
                setting: Setting::spacing(d0),
                d0,
                particles: 1,
                steps: 1,
                wall_s: 1.0,
                measures: vec![
                    Measure {
                        quantity: "girder_peak_Fx".into(),
                        unit: "N/m",
                        value: 100.0 + 4e4 * d0 * d0,
                        error: None,
                        reference: String::new(),
                    },
                    Measure {
                        quantity: "girder_peak_Fz".into(),
                        unit: "N/m",
                        value: if d0 == 0.02 { 60.0 } else { 50.0 },
                        error: None,
                        reference: String::new(),
                    },
                ],
                blow_up: None,
            })
            .collect();
        crate::io::parse_text_csv(&convergence_csv(&rungs)).unwrap()
    }

    #[test]
    fn the_study_band_or_not_applicable_with_the_values() {
        let [Block::Heading(_, title), _, Block::Table { rows, .. }] =
            convergence_blocks(&study_table(), 0.01)
        else {
            panic!("blocks")
        };
        assert_eq!(title, "Grid convergence");
        // F_x at d0 = 0.01 is 104; φ_ext = 100, GCI = 1.25 × 4/104 → band 104 ± 5.
        assert_eq!(rows[0][0], "girder_peak_Fx");
        assert_eq!(rows[0][3], "104");
        assert_eq!(rows[0][4], "99 to 109 (± 4.808 %, p = 2)");
        assert_eq!(rows[1][0], "girder_peak_Fz");
        assert_eq!(
            rows[1][4],
            "not applicable (oscillatory) (values 50, 60, 50)"
        );
    }

    #[test]
    fn four_significant_digits() {
        assert_eq!(sig("452"), "452");
        assert_eq!(sig("0.5897604885825598"), "0.5898");
        assert_eq!(sig("12093.4"), "12093");
        assert_eq!(sig("800.887"), "800.9");
        assert_eq!(sig("-0.0002622"), "-2.622e-4");
        assert_eq!(sig("inf"), "∞");
        assert_eq!(sig("fails"), "fails");
    }
}
