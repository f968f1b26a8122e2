//! Peaks, impulse and first exceedance of a force history on any (non-uniform) time grid.

use super::resample::check_series;
use super::PostError;

/// A value and the time it occurs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    pub value: f64,
    pub time: f64,
}

/// The extremes of a series: the largest |F| (value ≥ 0), the signed maximum and minimum.
/// Ties go to the earliest sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extremes {
    pub abs: Peak,
    pub max: Peak,
    pub min: Peak,
}

/// The extremes of (t, y) at the samples.
pub fn extremes(t: &[f64], y: &[f64]) -> Result<Extremes, PostError> {
    check_series(t, y)?;
    let first = Peak {
        value: y[0],
        time: t[0],
    };
    let mut e = Extremes {
        abs: Peak {
            value: y[0].abs(),
            time: t[0],
        },
        max: first,
        min: first,
    };
    for (&time, &value) in t.iter().zip(y).skip(1) {
        if value.abs() > e.abs.value {
            e.abs = Peak {
                value: value.abs(),
                time,
            };
        }
        if value > e.max.value {
            e.max = Peak { value, time };
        }
        if value < e.min.value {
            e.min = Peak { value, time };
        }
    }
    Ok(e)
}

/// The impulse ∫ y dt by the trapezoid rule on the samples as given (error ≤
/// (t_n − t_0) h_max² max|y''| / 12).
pub fn trapezoid(t: &[f64], y: &[f64]) -> Result<f64, PostError> {
    check_series(t, y)?;
    Ok(t.windows(2)
        .zip(y.windows(2))
        .map(|(t, y)| 0.5 * (t[1] - t[0]) * (y[0] + y[1]))
        .sum())
}

/// The first time |y| reaches `threshold`, linearly interpolated between samples; `None` if it
/// never does.
pub fn first_exceeding(t: &[f64], y: &[f64], threshold: f64) -> Result<Option<f64>, PostError> {
    check_series(t, y)?;
    if y[0].abs() >= threshold {
        return Ok(Some(t[0]));
    }
    for i in 1..t.len() {
        let (a, b) = (y[i - 1].abs(), y[i].abs());
        if b >= threshold {
            let s = (threshold - a) / (b - a);
            return Ok(Some(t[i - 1] + s * (t[i] - t[i - 1])));
        }
    }
    Ok(None)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::post::resample;
    use std::f64::consts::PI;

    #[test]
    fn extremes_of_a_signed_series() {
        let t = [0.0, 0.1, 0.3, 0.35, 0.5];
        let y = [0.5, 2.0, -3.0, 1.0, 2.0];
        let e = extremes(&t, &y).unwrap();
        assert_eq!(
            e.abs,
            Peak {
                value: 3.0,
                time: 0.3
            }
        );
        assert_eq!(
            e.max,
            Peak {
                value: 2.0,
                time: 0.1
            }
        );
        assert_eq!(
            e.min,
            Peak {
                value: -3.0,
                time: 0.3
            }
        );
    }

    #[test]
    fn impulse_of_a_half_sine_pulse() {
        // A sin(ωt) on [0, π/ω], zero after: exact impulse 2A/ω. Trapezoid bound
        // (π/ω) h² A ω² / 12 with h the largest step; the error must also be > 0 bound/100
        // (the rule underestimates a concave pulse), so a rule that is exact by accident fails.
        let (amp, omega) = (3.0e4, 2.0 * PI * 2.0);
        let end = PI / omega;
        let mut t = vec![0.0];
        let mut i = 0;
        while t[i] < end {
            let h = 1e-3 * (1.0 + 0.8 * (i as f64 * 0.37).sin().abs());
            t.push((t[i] + h).min(end));
            i += 1;
        }
        let y: Vec<f64> = t.iter().map(|&s| amp * (omega * s).sin()).collect();
        let exact = 2.0 * amp / omega;
        let hmax = t.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
        let bound = end * hmax * hmax * amp * omega * omega / 12.0;
        let raw = trapezoid(&t, &y).unwrap();
        eprintln!(
            "post: half-sine impulse exact {exact:.6}, trapezoid {raw:.6} (bound {bound:.2e})"
        );
        assert!(
            exact - raw > 0.0 && exact - raw < bound,
            "{raw} vs {exact}, bound {bound}"
        );
        // Resampled at the median step: the grid stops at the last point before `end`, so the
        // missing tail (< h, where |y| < A ω h) adds at most A ω h²/2 to the bound.
        let u = resample(&t, &y, None).unwrap();
        let res = trapezoid(&u.times(), &u.values).unwrap();
        let interp = end * hmax * hmax * amp * omega * omega / 8.0;
        let tail = amp * omega * u.dt * u.dt / 2.0;
        let err = (res - exact).abs();
        eprintln!("post: half-sine impulse resampled {res:.6}");
        assert!(err < bound + interp + tail, "{res} vs {exact}");
    }

    #[test]
    fn first_exceedance_is_interpolated() {
        let t = [0.0, 1.0, 2.0, 3.0];
        let y = [0.0, -1.0, -3.0, 5.0];
        assert_eq!(first_exceeding(&t, &y, 2.0).unwrap(), Some(1.5));
        assert_eq!(first_exceeding(&t, &y, 0.0).unwrap(), Some(0.0));
        assert_eq!(first_exceeding(&t, &y, 6.0).unwrap(), None);
        assert!(first_exceeding(&t, &y[..3], 1.0).is_err());
    }
}
