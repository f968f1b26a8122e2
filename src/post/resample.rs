//! Resampling of a series on the solver's adaptive steps onto a uniform time grid by linear
//! interpolation, so a recursive (Butterworth) filter with one sample rate can be applied.

use super::PostError;

/// A series on the uniform grid t_k = t0 + k·dt, k = 0 … len − 1.
#[derive(Debug, Clone, PartialEq)]
pub struct Uniform {
    pub t0: f64,
    pub dt: f64,
    pub values: Vec<f64>,
}

impl Uniform {
    /// The time of sample `k`.
    pub fn time(&self, k: usize) -> f64 {
        self.t0 + k as f64 * self.dt
    }

    /// The sample rate 1/dt in Hz.
    pub fn rate(&self) -> f64 {
        1.0 / self.dt
    }

    /// All grid times.
    pub fn times(&self) -> Vec<f64> {
        (0..self.values.len()).map(|k| self.time(k)).collect()
    }
}

/// Check a series: equal lengths, at least 2 samples, finite values, finite and strictly
/// increasing times.
pub fn check_series(t: &[f64], y: &[f64]) -> Result<(), PostError> {
    if t.len() != y.len() {
        return Err(PostError::LengthMismatch {
            times: t.len(),
            values: y.len(),
        });
    }
    if t.len() < 2 {
        return Err(PostError::TooFewSamples(t.len()));
    }
    for (index, (&ti, &yi)) in t.iter().zip(y).enumerate() {
        if !ti.is_finite() {
            return Err(PostError::NonFiniteTime { index, value: ti });
        }
        if !yi.is_finite() {
            return Err(PostError::NonFiniteValue { index, value: yi });
        }
        if index > 0 && ti <= t[index - 1] {
            return Err(PostError::NonMonotoneTime {
                index,
                before: t[index - 1],
                after: ti,
            });
        }
    }
    Ok(())
}

/// The median of the steps t[i+1] − t[i] (of a checked series).
pub fn median_step(t: &[f64]) -> f64 {
    let mut d: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
    d.sort_by(f64::total_cmp);
    let m = d.len() / 2;
    if d.len() % 2 == 1 {
        d[m]
    } else {
        0.5 * (d[m - 1] + d[m])
    }
}

/// Resample (t, y) onto t0 = t[0], dt = `step` (or the median Δt when `None`), up to the last
/// grid point not after t[n−1]. Linear interpolation: the error at a grid point inside
/// [t_i, t_i+1] is at most h_i²/8 · max|y''| there (h_i = t_i+1 − t_i).
pub fn resample(t: &[f64], y: &[f64], step: Option<f64>) -> Result<Uniform, PostError> {
    check_series(t, y)?;
    let dt = step.unwrap_or_else(|| median_step(t));
    if !(dt > 0.0 && dt.is_finite()) {
        return Err(PostError::BadStep(dt));
    }
    let t0 = t[0];
    let span = t[t.len() - 1] - t0;
    // The relative slack keeps the end point when span/dt is an integer up to round-off.
    let n = (span / dt * (1.0 + 1e-12)).floor() as usize + 1;
    let mut values = Vec::with_capacity(n);
    let mut i = 0;
    for k in 0..n {
        let tk = (t0 + k as f64 * dt).min(t[t.len() - 1]);
        while i + 2 < t.len() && t[i + 1] < tk {
            i += 1;
        }
        let s = (tk - t[i]) / (t[i + 1] - t[i]);
        values.push(y[i] + s * (y[i + 1] - y[i]));
    }
    Ok(Uniform { t0, dt, values })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Times with steps varying by a factor 3 (like adaptive Δt): h_i = 0.01 (1 + sin²(i/7)·2).
    fn variable_times(n: usize) -> Vec<f64> {
        let mut t = vec![0.0];
        for i in 0..n - 1 {
            let s = (i as f64 / 7.0).sin();
            t.push(t[i] + 0.01 * (1.0 + 2.0 * s * s));
        }
        t
    }

    #[test]
    fn smooth_function_within_the_interpolation_bound() {
        // f = sin(2π t) + 0.3 t², |f''| ≤ 4π² + 0.6 everywhere.
        let f = |t: f64| (2.0 * std::f64::consts::PI * t).sin() + 0.3 * t * t;
        let f2max = 4.0 * std::f64::consts::PI.powi(2) + 0.6;
        let t = variable_times(400);
        let y: Vec<f64> = t.iter().map(|&x| f(x)).collect();
        let u = resample(&t, &y, None).unwrap();
        assert!(u.dt > 0.01 && u.dt < 0.03, "median step {}", u.dt);
        assert!(u.time(u.values.len() - 1) <= t[t.len() - 1]);
        assert!(u.time(u.values.len()) > t[t.len() - 1]);
        let mut worst = 0.0_f64;
        for (k, &v) in u.values.iter().enumerate() {
            let tk = u.time(k);
            let i = t.partition_point(|&x| x <= tk).clamp(1, t.len() - 1) - 1;
            let h = t[i + 1] - t[i];
            let bound = h * h / 8.0 * f2max;
            let err = (v - f(tk)).abs();
            assert!(
                err <= bound * (1.0 + 1e-9),
                "t={tk}: error {err} > bound {bound}"
            );
            worst = worst.max(err / bound);
        }
        eprintln!(
            "post: resampling worst error/bound {worst:.3} over {} points",
            u.values.len()
        );
        // The bound is attained only where |f''| is largest: the worst ratio is well inside it
        // but not vanishing (a nearest-sample resampler gives ratios far above 1).
        assert!(worst > 0.1, "worst error/bound {worst}");
    }

    #[test]
    fn given_step_and_exact_end_point() {
        let t = [0.0, 0.3, 1.0];
        let y = [1.0, 1.6, 3.0];
        let u = resample(&t, &y, Some(0.1)).unwrap();
        assert_eq!(u.values.len(), 11);
        for (k, v) in u.values.iter().enumerate() {
            assert!((v - (1.0 + 2.0 * u.time(k))).abs() < 1e-12);
        }
        assert!((u.rate() - 10.0).abs() < 1e-12);
    }

    #[test]
    fn bad_series_are_errors() {
        assert_eq!(
            resample(&[0.0], &[1.0], None),
            Err(PostError::TooFewSamples(1))
        );
        assert!(matches!(
            resample(&[0.0, 0.2, 0.1], &[1.0; 3], None),
            Err(PostError::NonMonotoneTime { index: 2, .. })
        ));
        assert!(matches!(
            resample(&[0.0, 0.1, 0.1], &[1.0; 3], None),
            Err(PostError::NonMonotoneTime { index: 2, .. })
        ));
        assert!(matches!(
            resample(&[0.0, f64::NAN], &[1.0; 2], None),
            Err(PostError::NonFiniteTime { index: 1, .. })
        ));
        assert!(matches!(
            resample(&[0.0, 1.0], &[1.0, f64::INFINITY], None),
            Err(PostError::NonFiniteValue { index: 1, .. })
        ));
        assert!(matches!(
            resample(&[0.0, 1.0], &[1.0], None),
            Err(PostError::LengthMismatch { .. })
        ));
        assert_eq!(
            resample(&[0.0, 1.0], &[1.0; 2], Some(0.0)),
            Err(PostError::BadStep(0.0))
        );
    }
}
