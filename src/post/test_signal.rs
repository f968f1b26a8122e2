//! Test signals and their measurement, shared by the post tests.

use std::f64::consts::PI;

/// n samples of amp·sin(2π f k / fs).
pub fn sine(amp: f64, f: f64, fs: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| amp * (2.0 * PI * f * k as f64 / fs).sin())
        .collect()
}

/// Amplitude and phase φ of y_k ≈ A sin(2π f k/fs + φ), k counted from the slice start, by
/// projection on sin and cos (exact when the slice holds whole periods).
pub fn amplitude_phase(y: &[f64], f: f64, fs: f64) -> (f64, f64) {
    let (mut s, mut c) = (0.0, 0.0);
    for (k, v) in y.iter().enumerate() {
        let w = 2.0 * PI * f * k as f64 / fs;
        s += v * w.sin();
        c += v * w.cos();
    }
    let n = y.len() as f64;
    let (a, b) = (2.0 * s / n, 2.0 * c / n);
    (a.hypot(b), b.atan2(a))
}

/// A deterministic uniform noise in [−1, 1) (64-bit LCG, Knuth's MMIX constants).
pub fn noise(n: usize, seed: u64) -> Vec<f64> {
    let mut x = seed;
    (0..n)
        .map(|_| {
            x = x
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (x >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        })
        .collect()
}
