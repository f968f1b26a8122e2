//! Digital Butterworth low-pass filters, designed by the bilinear transform with pre-warping
//! (Oppenheim & Schafer, Discrete-Time Signal Processing, 3rd ed., §7.2) and realised as
//! cascaded second-order sections.
//!
//! Analog prototype of order N and cutoff Ω_c: poles s_k = Ω_c exp(iπ(2k + N − 1)/(2N)),
//! k = 1 … N, no finite zeros. The cutoff is pre-warped, Ω_c = 2 f_s tan(π f_c / f_s), so the
//! digital filter has |H|² = 1/(1 + (tan(πf/f_s)/tan(πf_c/f_s))^{2N}) exactly: −3.01 dB at f_c.
//! Each pole maps to z = (2f_s + s)/(2f_s − s), each zero to z = −1; a conjugate pair makes one
//! section, the real pole of odd N a first-order one; every section has unit gain at DC.
//!
//! **Cutoff convention.** Filtering forward and backward ([`super::filtfilt`]) squares the
//! gain: a design cutoff f_c is −3 dB per pass and −6 dB after filtfilt. [`Cutoff::PerPass`]
//! gives the design cutoff (the common `filtfilt(butter(N, f_c))` usage, and what the paper's
//! "15 Hz" and the case setting mean); [`Cutoff::Effective`] gives the frequency where the
//! squared (filtfilt) response is −3 dB, and the design cutoff is moved up to put it there.

use super::section::Section;
use super::PostError;
use nalgebra::Complex;
use std::f64::consts::PI;

/// Which response a cutoff frequency (Hz) refers to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Cutoff {
    /// −3 dB of one pass: the design cutoff (−6 dB after filtfilt).
    PerPass(f64),
    /// −3 dB of the forward–backward response |H|².
    Effective(f64),
}

impl Cutoff {
    /// The given frequency in Hz.
    pub fn hz(self) -> f64 {
        match self {
            Cutoff::PerPass(f) | Cutoff::Effective(f) => f,
        }
    }

    /// The design (per-pass) cutoff in Hz for order `n` at sample rate `fs`.
    ///
    /// For `Effective(f_e)`: |H(f_e)|⁴ = ½ means (t_e/t_c)^{2N} = √2 − 1 with t = tan(πf/f_s),
    /// so t_c = t_e (√2 − 1)^{−1/(2N)} — exact for the bilinear design above.
    pub fn design_hz(self, n: usize, fs: f64) -> f64 {
        match self {
            Cutoff::PerPass(f) => f,
            Cutoff::Effective(f) => {
                let te = (PI * f / fs).tan();
                let tc = te * (2f64.sqrt() - 1.0).powf(-1.0 / (2.0 * n as f64));
                tc.atan() * fs / PI
            }
        }
    }
}

/// A designed low-pass filter.
#[derive(Debug, Clone, PartialEq)]
pub struct Butterworth {
    pub order: usize,
    /// Sample rate in Hz.
    pub fs: f64,
    /// The per-pass −3 dB frequency in Hz.
    pub design_hz: f64,
    pub sections: Vec<Section>,
}

impl Butterworth {
    /// Design a filter of order 1–8 for `cutoff` at sample rate `fs` (Hz). The design cutoff
    /// must lie strictly inside (0, f_s/2).
    pub fn new(order: usize, cutoff: Cutoff, fs: f64) -> Result<Self, PostError> {
        if !(1..=8).contains(&order) {
            return Err(PostError::BadOrder(order));
        }
        if !(fs > 0.0 && fs.is_finite()) {
            return Err(PostError::NotPositive {
                name: "sample rate",
                value: fs,
            });
        }
        let nyquist = 0.5 * fs;
        let bad = |f: f64| !(f > 0.0 && f < nyquist);
        if bad(cutoff.hz()) || bad(cutoff.design_hz(order, fs)) {
            return Err(PostError::BadCutoff {
                cutoff: cutoff.hz(),
                nyquist,
            });
        }
        let design_hz = cutoff.design_hz(order, fs);
        let k = 2.0 * fs;
        let wc = k * (PI * design_hz / fs).tan();
        let bilinear = |s: Complex<f64>| (k + s) / (k - s);
        let mut sections = Vec::with_capacity(order.div_ceil(2));
        for j in 1..=order / 2 {
            let theta = PI * (2 * j + order - 1) as f64 / (2 * order) as f64;
            let z = bilinear(Complex::from_polar(wc, theta));
            let a = [1.0, -2.0 * z.re, z.norm_sqr()];
            let g = a.iter().sum::<f64>() / 4.0;
            sections.push(Section {
                b: [g, 2.0 * g, g],
                a,
            });
        }
        if order % 2 == 1 {
            let z = bilinear(Complex::new(-wc, 0.0)).re;
            let g = (1.0 - z) / 2.0;
            sections.push(Section {
                b: [g, g, 0.0],
                a: [1.0, -z, 0.0],
            });
        }
        Ok(Butterworth {
            order,
            fs,
            design_hz,
            sections,
        })
    }

    /// The complex response of one pass at `f` Hz.
    pub fn response(&self, f: f64) -> Complex<f64> {
        let omega = 2.0 * PI * f / self.fs;
        self.sections.iter().map(|s| s.response(omega)).product()
    }

    /// The gain of one pass at `f` Hz, in dB.
    pub fn gain_db(&self, f: f64) -> f64 {
        20.0 * self.response(f).norm().log10()
    }

    /// One forward pass from rest (causal; delays the signal by the filter's phase delay).
    pub fn filter(&self, x: &[f64]) -> Vec<f64> {
        let mut y = x.to_vec();
        for s in &self.sections {
            s.run(&mut y, [0.0; 2]);
        }
        y
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::post::test_signal::{amplitude_phase, sine};

    /// −10 log10 2: the half-power gain.
    const HALF_POWER_DB: f64 = -3.010_299_956_639_812;

    #[test]
    fn gain_at_the_cutoff_is_half_power() {
        // Exact by construction (pre-warping); 0.01 dB is the brief's tolerance, round-off is
        // ~1e-13 dB. A wrong pole angle or a missing pre-warp misses by > 0.1 dB at fc/fs = 0.2.
        for order in [1, 2, 3, 4, 5, 6, 7, 8] {
            for (fc, fs) in [(15.0, 1000.0), (200.0, 1000.0)] {
                let f = Butterworth::new(order, Cutoff::PerPass(fc), fs).unwrap();
                let g = f.gain_db(fc);
                eprintln!("post: N={order} fc/fs={}: |H(fc)| = {g:.6} dB", fc / fs);
                assert!(
                    (g - HALF_POWER_DB).abs() < 0.01,
                    "N={order} fc={fc}: {g} dB"
                );
                assert!(
                    (f.response(0.0).norm() - 1.0).abs() < 1e-12,
                    "DC gain N={order}"
                );
            }
        }
    }

    #[test]
    fn measured_gain_at_the_cutoff() {
        // A sine at fc through one causal pass, amplitude fitted over whole periods after the
        // transient: −3.01 dB within 0.01 dB (the fit over 200 periods is exact to ~1e-6 dB).
        let (fs, fc) = (1000.0, 20.0);
        for order in [2, 4, 6] {
            let f = Butterworth::new(order, Cutoff::PerPass(fc), fs).unwrap();
            let x = sine(1.0, fc, fs, 20_000);
            let y = f.filter(&x);
            let (amp, _) = amplitude_phase(&y[10_000..], fc, fs);
            let g = 20.0 * amp.log10();
            eprintln!("post: N={order}: measured one-pass gain at fc {g:.6} dB");
            assert!((g - HALF_POWER_DB).abs() < 0.01, "N={order}: {g} dB");
        }
    }

    #[test]
    fn attenuation_at_ten_times_the_cutoff() {
        // The analog response at 10 fc is −10 log10(1 + 10^{2N}) = −20N dB − < 0.05 dB; at
        // fc/fs = 0.001 the bilinear warping adds 20N log10(tan(0.01π)/(10 tan(0.001π))) < 0.03
        // dB, so 0.5 dB is the asymptote's tolerance, not the design's error.
        for order in 1..=8 {
            let f = Butterworth::new(order, Cutoff::PerPass(1.0), 1000.0).unwrap();
            let g = f.gain_db(10.0);
            let want = -20.0 * order as f64;
            eprintln!("post: N={order}: gain at 10 fc {g:.3} dB");
            assert!((g - want).abs() < 0.5, "N={order}: {g} dB vs {want}");
        }
    }

    #[test]
    fn effective_cutoff_is_half_power_after_two_passes() {
        for order in [2, 4, 6] {
            let f = Butterworth::new(order, Cutoff::Effective(15.0), 500.0).unwrap();
            assert!(f.design_hz > 15.0);
            let g2 = 2.0 * f.gain_db(15.0);
            assert!((g2 - HALF_POWER_DB).abs() < 1e-9, "N={order}: {g2} dB");
            let p = Butterworth::new(order, Cutoff::PerPass(15.0), 500.0).unwrap();
            assert!((2.0 * p.gain_db(15.0) - 2.0 * HALF_POWER_DB).abs() < 1e-9);
        }
    }

    #[test]
    fn sections_are_stable_and_sized() {
        for order in 1..=8 {
            let f = Butterworth::new(order, Cutoff::PerPass(0.5), 1000.0).unwrap();
            assert_eq!(f.sections.len(), order.div_ceil(2));
            for s in &f.sections {
                // |poles| < 1 ⇔ |a2| < 1 and |a1| < 1 + a2 (the stability triangle).
                assert!(s.a[2].abs() < 1.0 && s.a[1].abs() < 1.0 + s.a[2], "{s:?}");
            }
        }
    }

    #[test]
    fn bad_designs_are_errors() {
        let e = |n, c, fs| Butterworth::new(n, c, fs).unwrap_err();
        assert_eq!(e(0, Cutoff::PerPass(1.0), 10.0), PostError::BadOrder(0));
        assert_eq!(e(9, Cutoff::PerPass(1.0), 10.0), PostError::BadOrder(9));
        assert!(matches!(
            e(2, Cutoff::PerPass(5.0), 10.0),
            PostError::BadCutoff { .. }
        ));
        assert!(matches!(
            e(2, Cutoff::Effective(6.0), 10.0),
            PostError::BadCutoff { .. }
        ));
        assert!(matches!(
            e(2, Cutoff::PerPass(1.0), 0.0),
            PostError::NotPositive { .. }
        ));
    }
}
