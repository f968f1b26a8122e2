//! The summary of one force history from the simulate stage's `forces.csv` (columns `t`, then
//! `walls_f{x,z}_pressure`, `walls_f{x,z}_viscous`, with `y` in 3D): raw peak, filtered peak
//! (resampled to the median Δt, Butterworth forward–backward) and impulse.

use super::{extremes, filtfilt, resample, trapezoid, Butterworth, Cutoff, Extremes, PostError};
use crate::io::parse_csv;

/// Peaks are of |F| (N per unit width in 2D, N in 3D); times in s; impulse in N·s.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    pub raw_peak: f64,
    pub raw_peak_time: f64,
    pub filtered_peak: f64,
    pub filtered_peak_time: f64,
    /// ∫F dt by the trapezoid rule on the solver's own steps.
    pub impulse: f64,
    /// The same on the uniform grid the filter ran on (a check of the resampling).
    pub impulse_resampled: f64,
    /// Signed maxima and minima (for lift, uplift and downward), raw and filtered.
    pub raw_extremes: Extremes,
    pub filtered_extremes: Extremes,
    /// The filter's sample rate and per-pass design cutoff, Hz.
    pub sample_rate: f64,
    pub design_cutoff: f64,
}

/// The values of `column` in a parsed table; a name without a part suffix, such as
/// `walls_fx`, is the sum of its `_pressure` and `_viscous` columns.
pub(crate) fn column_values(
    header: &[String],
    rows: &[Vec<f64>],
    column: &str,
) -> Result<Vec<f64>, PostError> {
    let index = |name: &str| header.iter().position(|h| h == name);
    let parts: Vec<usize> = match index(column) {
        Some(i) => vec![i],
        None => ["pressure", "viscous"]
            .iter()
            .filter_map(|p| index(&format!("{column}_{p}")))
            .collect(),
    };
    if parts.is_empty() {
        return Err(PostError::NoColumn {
            column: column.to_owned(),
            columns: header.join(", "),
        });
    }
    Ok(rows
        .iter()
        .map(|r| parts.iter().map(|&i| r[i]).sum())
        .collect())
}

/// A series low-pass filtered on a uniform grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Filtered {
    pub t: Vec<f64>,
    pub values: Vec<f64>,
    /// The filter's sample rate and per-pass design cutoff, Hz.
    pub sample_rate: f64,
    pub design_cutoff: f64,
}

/// Summarise one history (t, f) on the solver's steps: resampled to the median Δt and
/// filtered with a Butterworth of `order` and `cutoff` forward and backward; also returns the
/// filtered series.
pub fn summarise_series(
    t: &[f64],
    f: &[f64],
    cutoff: Cutoff,
    order: usize,
) -> Result<(Summary, Filtered), PostError> {
    let raw = extremes(t, f)?;
    let uniform = resample(t, f, None)?;
    let filter = Butterworth::new(order, cutoff, uniform.rate())?;
    let grid = uniform.times();
    let values = filtfilt(&filter, &uniform.values);
    let filtered = extremes(&grid, &values)?;
    let summary = Summary {
        raw_peak: raw.abs.value,
        raw_peak_time: raw.abs.time,
        filtered_peak: filtered.abs.value,
        filtered_peak_time: filtered.abs.time,
        impulse: trapezoid(t, f)?,
        impulse_resampled: trapezoid(&grid, &uniform.values)?,
        raw_extremes: raw,
        filtered_extremes: filtered,
        sample_rate: filter.fs,
        design_cutoff: filter.design_hz,
    };
    Ok((
        summary,
        Filtered {
            t: grid,
            values,
            sample_rate: filter.fs,
            design_cutoff: filter.design_hz,
        },
    ))
}

/// Summarise `column` of forces.csv text, filtered with a Butterworth of `order` and `cutoff`.
pub fn summarise(
    csv: &str,
    column: &str,
    cutoff: Cutoff,
    order: usize,
) -> Result<Summary, PostError> {
    let (header, rows) = parse_csv(csv).map_err(PostError::Table)?;
    let t = column_values(&header, &rows, "t")?;
    let f = column_values(&header, &rows, column)?;
    Ok(summarise_series(&t, &f, cutoff, order)?.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::CsvTable;
    use crate::post::test_signal::noise;
    use std::f64::consts::PI;

    /// A 2D forces.csv on adaptive steps: F_x = a half-sine surge pulse of 1200 N/m over
    /// [0.5, 1.5] s (pressure part), a −5 % viscous part, and ±100 N/m of uniform white noise
    /// (σ = 58 N/m); F_z = 0.
    fn synthetic_forces() -> (String, f64, f64) {
        let mut table = CsvTable::new(&[
            "t",
            "walls_fx_pressure",
            "walls_fz_pressure",
            "walls_fx_viscous",
            "walls_fz_viscous",
        ]);
        let pulse = |t: f64| {
            if (0.5..=1.5).contains(&t) {
                1200.0 * (PI * (t - 0.5)).sin()
            } else {
                0.0
            }
        };
        let n = 4000;
        let jitter = noise(n, 7);
        let hiss = noise(n, 11);
        let mut t = 0.0;
        for k in 0..n {
            let clean = pulse(t);
            table.push_row(&[t, clean + 100.0 * hiss[k], 0.0, -0.05 * clean, 0.0]);
            // Δt between 0.4 and 0.6 ms, like the solver's CFL-limited steps.
            t += 5e-4 * (1.0 + 0.2 * jitter[k]);
        }
        // Peak 0.95·1200 at t = 1 s; impulse 0.95·2·1200/π.
        (table.to_csv(), 0.95 * 1200.0, 0.95 * 2.0 * 1200.0 / PI)
    }

    #[test]
    fn synthetic_forces_csv() {
        let (csv, peak, impulse) = synthetic_forces();
        let s = summarise(&csv, "walls_fx", Cutoff::PerPass(15.0), 4).unwrap();
        eprintln!("post: synthetic forces.csv {s:?}; clean peak {peak:.3}, impulse {impulse:.4}");
        // The raw peak carries the noise: above the clean peak by most of the 100 N/m.
        assert!(s.raw_peak > peak + 50.0, "raw {}", s.raw_peak);
        // 15 Hz against a 0.5 Hz pulse: the noise left is σ √(B/f_Nyquist), B ≈ 0.94·15 Hz the
        // noise bandwidth of |H|⁴, ≈ 58·√(14/1000) ≈ 7 N/m (0.6 %): the filtered peak is the
        // clean one within 2 % (3σ). The top is flat: the pulse is within 2σ (14 N/m) of its
        // maximum over |t − 1 s| < √(2·14/1140)/π = 0.05 s, so the noise may move the time so far.
        let rel = |a: f64, b: f64| (a / b - 1.0).abs();
        assert!(rel(s.filtered_peak, peak) < 0.02, "filtered {s:?}");
        assert!((s.filtered_peak_time - 1.0).abs() < 0.05, "{s:?}");
        // Zero-mean noise integrates to σ √(Δt T) ≈ 1.8 N·s of 726 (0.25 %): within 1 %.
        assert!(rel(s.impulse, impulse) < 0.01, "impulse {s:?}");
        assert!(rel(s.impulse_resampled, s.impulse) < 0.01);
        assert!(
            (s.sample_rate - 2000.0).abs() < 20.0,
            "fs {}",
            s.sample_rate
        );
        assert_eq!(s.design_cutoff, 15.0);
        // The pulse is positive: the filtered maximum is the |F| peak, the minimum is noise
        // (σ ≈ 7 N/m after filtering: 50 N/m is 7σ).
        assert_eq!(s.filtered_extremes.max.value, s.filtered_peak);
        assert!(s.filtered_extremes.min.value.abs() < 50.0, "{s:?}");
        // The pressure part alone is 1/0.95 larger.
        let p = summarise(&csv, "walls_fx_pressure", Cutoff::PerPass(15.0), 4).unwrap();
        assert!((p.impulse / s.impulse - 1.0 / 0.95).abs() < 0.01);
    }

    #[test]
    fn unknown_column_and_bad_table_are_errors() {
        let (csv, _, _) = synthetic_forces();
        let e = summarise(&csv, "walls_fy", Cutoff::PerPass(15.0), 4).unwrap_err();
        assert!(matches!(e, PostError::NoColumn { .. }), "{e}");
        assert!(e.to_string().contains("walls_fx_pressure"), "{e}");
        let e = summarise("t,fx\n0,1\n0,2\n", "fx", Cutoff::PerPass(1.0), 2).unwrap_err();
        assert!(matches!(e, PostError::NonMonotoneTime { .. }), "{e}");
        let e = summarise("t,fx\n0,1,2\n", "fx", Cutoff::PerPass(1.0), 2).unwrap_err();
        assert!(matches!(e, PostError::Table(_)), "{e}");
    }
}
