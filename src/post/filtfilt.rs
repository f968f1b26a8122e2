//! Zero-phase filtering: the filter run forward, then backward over the reversed output
//! (Gustafsson, "Determining the initial states in forward-backward filtering", IEEE Trans.
//! Signal Processing 44, 1996; scipy.signal.sosfiltfilt). The phase cancels and the gain is
//! squared: a Butterworth design cutoff is −6 dB after filtfilt (see [`super::Cutoff`]).
//!
//! Edges: the series is extended at each end by its odd reflection about the end value
//! (2x₀ − x_k), which continues value and slope, and every section starts in the steady state
//! of the first extended sample, so a constant passes unchanged and a trend has no start-up
//! transient.

use super::section::Section;
use super::Butterworth;

/// scipy's padding for second-order sections, 3 (2·sections + 1) samples: enough for a
/// constant, short for a trend when f_c ≪ f_s.
pub fn scipy_padlen(filter: &Butterworth) -> usize {
    3 * (2 * filter.sections.len() + 1)
}

/// The default padding: scipy's, or the samples over which the slowest pole's transient
/// decays by 10⁻⁶ (r^k = 10⁻⁶, r the largest pole radius), whichever is longer. An odd
/// reflection continues a linear trend exactly, so the start-up transient of a trend dies in
/// the padding instead of in the data (ramp, 15 Hz, N = 4, 1 kHz: end error 1.3e-2 with
/// scipy's 15 samples, see the test `ramp_is_unchanged`).
pub fn default_padlen(filter: &Butterworth) -> usize {
    let radius = filter
        .sections
        .iter()
        .map(|s| {
            if s.a[2] == 0.0 {
                s.a[1].abs()
            } else {
                s.a[2].sqrt()
            }
        })
        .fold(0.0, f64::max);
    let decay = (1e-6f64.ln() / radius.ln()).ceil() as usize;
    decay.max(scipy_padlen(filter))
}

/// Zero-phase filtering of a uniformly sampled `x` with the default padding (at most
/// len − 1 samples; a series of 0 or 1 samples is returned as is).
pub fn filtfilt(filter: &Butterworth, x: &[f64]) -> Vec<f64> {
    filtfilt_padded(filter, x, default_padlen(filter))
}

/// Zero-phase filtering with `padlen` samples of odd reflection at each end.
pub fn filtfilt_padded(filter: &Butterworth, x: &[f64], padlen: usize) -> Vec<f64> {
    let n = x.len();
    if n < 2 {
        return x.to_vec();
    }
    let pad = padlen.min(n - 1);
    let mut ext = Vec::with_capacity(n + 2 * pad);
    ext.extend((1..=pad).rev().map(|k| 2.0 * x[0] - x[k]));
    ext.extend_from_slice(x);
    ext.extend((1..=pad).map(|k| 2.0 * x[n - 1] - x[n - 1 - k]));
    pass(&filter.sections, &mut ext);
    ext.reverse();
    pass(&filter.sections, &mut ext);
    ext.reverse();
    ext[pad..pad + n].to_vec()
}

/// One pass of the cascade, each section from the steady state of its input's first sample.
fn pass(sections: &[Section], x: &mut [f64]) {
    for s in sections {
        s.run_steady(x);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::post::test_signal::{amplitude_phase, noise, sine};
    use crate::post::{extremes, Cutoff};
    use std::f64::consts::PI;

    fn design(order: usize, fc: f64, fs: f64) -> Butterworth {
        Butterworth::new(order, Cutoff::PerPass(fc), fs).unwrap()
    }

    #[test]
    fn constant_passes_unchanged() {
        // Steady-state initial conditions make this exact up to round-off (1e-12 of 7.5);
        // starting the passes from rest instead gives errors of order 1 near both ends.
        for order in 1..=8 {
            let f = design(order, 2.0, 1000.0);
            for n in [2, 5, 40, 3000] {
                let y = filtfilt(&f, &vec![7.5; n]);
                assert_eq!(y.len(), n);
                let err = y.iter().map(|v| (v - 7.5).abs()).fold(0.0, f64::max);
                eprintln!("post: N={order} n={n}: constant error {err:.1e}");
                assert!(err < 1e-12, "N={order} n={n}: {err}");
            }
        }
    }

    #[test]
    fn ramp_is_unchanged() {
        // A zero-phase filter with unit DC gain has a symmetric impulse response of unit sum,
        // so it passes a ramp exactly once the start-up transient has decayed. With scipy's
        // 15-sample padding that transient (~slope × one-pass delay) reaches into the data;
        // the default padding lets it decay by 10⁻⁶ first: 1e-6 × the slope·delay 0.042 bounds
        // the error, 1e-7, everywhere.
        let (fs, fc) = (1000.0, 15.0);
        let x: Vec<f64> = (0..2000).map(|k| k as f64 / fs).collect();
        let f = design(4, fc, fs);
        let worst = |y: &[f64]| {
            y.iter()
                .zip(&x)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max)
        };
        let short = worst(&filtfilt_padded(&f, &x, scipy_padlen(&f)));
        let long = worst(&filtfilt(&f, &x));
        eprintln!("post: ramp through filtfilt 15 Hz N=4 at 1 kHz: max error {short:.2e} with scipy's padding ({}), {long:.1e} with the default ({})", scipy_padlen(&f), default_padlen(&f));
        assert!(long < 1e-7, "default padding {long}");
        assert!(short > 1e-3, "scipy padding {short}");
    }

    #[test]
    fn noisy_sine_peak() {
        // 1 Hz unit sine + uniform noise ±0.1 (σ = 0.058) at 2 kHz, 5 Hz order 4: the noise left
        // is σ √(B/f_Nyquist) with B ≈ 0.94 f_c the noise bandwidth of |H|⁴, ≈ 0.004, so the
        // filtered peak is the clean one within 2 % (≈ 5σ); the raw peak is off by > 5 %.
        let (fs, f) = (2000.0, 1.0);
        let clean = sine(1.0, f, fs, 8000);
        let x: Vec<f64> = clean
            .iter()
            .zip(noise(8000, 3))
            .map(|(c, e)| c + 0.1 * e)
            .collect();
        let t: Vec<f64> = (0..x.len()).map(|k| k as f64 / fs).collect();
        let raw = extremes(&t, &x).unwrap();
        assert!(raw.max.value > 1.05, "raw peak {}", raw.max.value);
        let y = filtfilt(&design(4, 5.0, fs), &x);
        let e = extremes(&t, &y).unwrap();
        eprintln!(
            "post: noisy sine raw peak {:.4}, filtered {:.4} / {:.4} at {:.4} s",
            raw.max.value, e.max.value, e.min.value, e.max.time
        );
        assert!(
            (e.max.value - 1.0).abs() < 0.02,
            "filtered peak {}",
            e.max.value
        );
        assert!(
            (e.min.value + 1.0).abs() < 0.02,
            "filtered trough {}",
            e.min.value
        );
        // Peaks of sin(2πt) at t = 0.25 + m s; the filtered one within 0.05 period.
        let phase = (e.max.time - 0.25).rem_euclid(1.0);
        assert!(phase.min(1.0 - phase) < 0.05, "peak at {}", e.max.time);
    }

    #[test]
    fn gain_at_the_cutoff_is_squared() {
        // −6.02 dB = 2 × (−3.01 dB); fitted over 100 whole periods in the middle of the series,
        // far from the edges (the fit is exact to ~1e-6 dB), so 0.01 dB as per pass.
        let (fs, fc) = (1000.0, 20.0);
        for order in [2, 4, 6] {
            let f = design(order, fc, fs);
            let x = sine(1.0, fc, fs, 20_000);
            let y = filtfilt(&f, &x);
            let (amp, phase) = amplitude_phase(&y[5_000..10_000], fc, fs);
            let g = 20.0 * amp.log10();
            eprintln!("post: N={order}: measured filtfilt gain at fc {g:.6} dB, phase {phase:.1e}");
            assert!(
                (g + 6.020_599_913_279_624).abs() < 0.01,
                "N={order}: {g} dB"
            );
            assert!(phase.abs() < 1e-6, "N={order}: phase {phase}");
            // Cutoff::Effective puts the −3.01 dB of the squared response at fc.
            let e = Butterworth::new(order, Cutoff::Effective(fc), fs).unwrap();
            let (amp, _) = amplitude_phase(&filtfilt(&e, &x)[5_000..10_000], fc, fs);
            let ge = 20.0 * amp.log10();
            eprintln!("post: N={order}: measured filtfilt gain at the effective cutoff {ge:.6} dB");
            assert!(
                (ge + 3.010_299_956_639_812).abs() < 0.01,
                "N={order}: {ge} dB"
            );
        }
    }

    /// The time (in samples) of the sample maximum of y[range], refined by a parabola.
    fn peak_sample(y: &[f64], from: usize, to: usize) -> f64 {
        let k = (from..to).max_by(|&i, &j| y[i].total_cmp(&y[j])).unwrap();
        let (l, c, r) = (y[k - 1], y[k], y[k + 1]);
        k as f64 + 0.5 * (l - r) / (l - 2.0 * c + r)
    }

    /// The phase delay −arg H(f)/ω in samples, from the analog prototype poles directly
    /// (bilinear: H_d(e^{iω}) = H_a(i·2fs tan(ω/2))), independent of the section code.
    fn analytic_phase_delay(order: usize, fc: f64, fs: f64, f: f64) -> f64 {
        let wc = 2.0 * fs * (PI * fc / fs).tan();
        let w = 2.0 * fs * (PI * f / fs).tan();
        let phase: f64 = (1..=order)
            .map(|k| {
                let th = PI * (2 * k + order - 1) as f64 / (2 * order) as f64;
                let (re, im) = (wc * th.cos(), wc * th.sin());
                -(w - im).atan2(-re)
            })
            .sum();
        -phase / (2.0 * PI * f / fs)
    }

    #[test]
    fn zero_phase_vs_one_pass_delay() {
        // A sine at fc/10. filtfilt: peak within one sample of the input's. One pass: delayed
        // by the analytic phase delay within 0.01 sample (the parabola refinement on 1000
        // samples per period is exact to ~1e-4 sample). At f ≪ fc the phase delay equals the
        // DC group delay 1/(Ω_c sin(π/2N)) up to O((f/fc)²): within 2 % here.
        let (fs, fc, f) = (1000.0, 10.0, 1.0);
        let x = sine(1.0, f, fs, 6000);
        let peak_in = 3250.0; // sin peaks at k = 250 + 1000 m
        for order in [2, 4, 6] {
            let filt = design(order, fc, fs);
            let zero = filtfilt(&filt, &x);
            let p0 = peak_sample(&zero, 2900, 3600);
            assert!((p0 - peak_in).abs() < 1.0, "N={order}: filtfilt peak {p0}");
            let one = filt.filter(&x);
            let delay = peak_sample(&one, 3100, 4100) - peak_in;
            let want = analytic_phase_delay(order, fc, fs, f);
            assert!((delay - want).abs() < 0.01, "N={order}: {delay} vs {want}");
            let wc = 2.0 * PI * fc / fs;
            let group0 = 1.0 / (wc * (PI / (2 * order) as f64).sin());
            eprintln!("post: N={order}: filtfilt peak shift {:.4}, one-pass delay {delay:.4} samples, phase delay {want:.4}, DC group delay {group0:.4}", p0 - peak_in);
            assert!(
                (delay / group0 - 1.0).abs() < 0.02,
                "N={order}: {delay} vs τg {group0}"
            );
            assert!(delay > 20.0, "N={order}: one pass must be delayed, {delay}");
        }
    }
}
