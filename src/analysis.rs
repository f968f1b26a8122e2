//! Measurements on a simulation state shared by tests, `calibrate` and `study`: hydrostatic
//! fits, surge fronts, deterministic jitter.

use crate::simulation::Simulation;
use crate::Vector;

/// Least-squares fit p = a + b z over the interior (non-surface) fluid particles.
#[derive(Debug, Clone, Copy)]
pub struct HydroFit {
    /// −b/(ρ₀ g): 1 for exact hydrostatics.
    pub slope_ratio: f64,
    /// z where the fitted p vanishes.
    pub zero_level: f64,
    /// The particle surface: highest fluid particle + d₀/2.
    pub surface: f64,
    /// RMS of p − (a + b z) over the fitted particles, divided by ρ₀ g H.
    pub noise: f64,
    pub samples: usize,
}

pub fn fit_hydrostatic<const D: usize>(sim: &Simulation<D>, gravity: f64) -> HydroFit {
    let f = &sim.state.fluid;
    let z = D - 1;
    let idx: Vec<usize> = (0..f.len()).filter(|&i| !f.free_surface[i]).collect();
    let n = idx.len() as f64;
    let (mut sz, mut sp, mut szz, mut szp) = (0.0, 0.0, 0.0, 0.0);
    for &i in &idx {
        let (x, p) = (f.pos[i][z], f.p[i]);
        sz += x;
        sp += p;
        szz += x * x;
        szp += x * p;
    }
    let b = (n * szp - sz * sp) / (n * szz - sz * sz);
    let a = (sp - b * sz) / n;
    let surface = f.pos.iter().map(|x| x[z]).fold(f64::NEG_INFINITY, f64::max) + 0.5 * sim.par.d0;
    let bottom = f.pos.iter().map(|x| x[z]).fold(f64::INFINITY, f64::min) - 0.5 * sim.par.d0;
    let scale = sim.par.rho0 * gravity * (surface - bottom);
    let rms = (idx
        .iter()
        .map(|&i| (f.p[i] - a - b * f.pos[i][z]).powi(2))
        .sum::<f64>()
        / n)
        .sqrt();
    HydroFit {
        slope_ratio: -b / (sim.par.rho0 * gravity),
        zero_level: -a / b,
        surface,
        noise: rms / scale,
        samples: idx.len(),
    }
}

/// The furthest fluid particle along +x (the surge front), plus d₀/2.
pub fn front_x<const D: usize>(sim: &Simulation<D>) -> f64 {
    sim.state
        .fluid
        .pos
        .iter()
        .map(|x| x[0])
        .fold(f64::NEG_INFINITY, f64::max)
        + 0.5 * sim.par.d0
}

/// The lowest and highest fluid particle centres (∞, −∞ without fluid).
pub fn height_range<const D: usize>(sim: &Simulation<D>) -> (f64, f64) {
    sim.state
        .fluid
        .pos
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x[D - 1]), b.max(x[D - 1]))
        })
}

/// Mean height of the fluid particles.
pub fn mean_height<const D: usize>(sim: &Simulation<D>) -> f64 {
    let f = &sim.state.fluid;
    f.pos.iter().map(|x| x[D - 1]).sum::<f64>() / f.len() as f64
}

/// Move every fluid particle by a uniform random offset in [−a, a] per axis (xorshift64*,
/// fixed seed: the same jitter on every run).
pub fn jitter<const D: usize>(sim: &mut Simulation<D>, amplitude: f64, seed: u64) {
    let mut s = seed.max(1);
    let mut next = || {
        s ^= s >> 12;
        s ^= s << 25;
        s ^= s >> 27;
        (s.wrapping_mul(0x2545F4914F6CDD1D) >> 11) as f64 / (1u64 << 53) as f64
    };
    for x in sim.state.fluid.pos.iter_mut() {
        let d = Vector::<D>::from_fn(|_, _| (2.0 * next() - 1.0) * amplitude);
        *x += d;
    }
}

/// Linear interpolation in a time series of (t, value) sorted by t (clamped at the ends).
pub fn interp(h: &[(f64, f64)], t: f64) -> f64 {
    let k = h.partition_point(|p| p.0 < t).clamp(1, h.len() - 1);
    let (a, b) = (h[k - 1], h[k]);
    a.1 + (b.1 - a.1) * (t - a.0) / (b.0 - a.0)
}

/// RMS relative error of a simulated history against reference points (t, value) with
/// 0 < t ≤ t_max, the history interpolated at the reference times.
pub fn rms_relative_error(history: &[(f64, f64)], reference: &[(f64, f64)], t_max: f64) -> f64 {
    let pts: Vec<_> = reference
        .iter()
        .filter(|p| p.0 > 0.0 && p.0 <= t_max)
        .collect();
    let sum: f64 = pts
        .iter()
        .map(|(t, z)| ((interp(history, *t) - z) / z).powi(2))
        .sum();
    (sum / pts.len() as f64).sqrt()
}
