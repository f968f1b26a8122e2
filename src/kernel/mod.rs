//! SPH smoothing kernels as values (no globals): Wendland C2 (default) and the cubic spline.
//! Wendland (1995) C2 with the normalisation of Dehnen & Aly (2012); cubic B-spline of
//! Monaghan & Lattanzio (1985). Both have support radius 2h.

use crate::Vector;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum KernelKind {
    WendlandC2,
    CubicSpline,
}

#[derive(Debug, Clone, Copy)]
pub struct Kernel {
    pub kind: KernelKind,
    pub h: f64,
    /// Normalisation constant σ/h^D.
    norm: f64,
}

impl Kernel {
    pub fn new(kind: KernelKind, h: f64, dim: usize) -> Self {
        use std::f64::consts::PI;
        let sigma = match (kind, dim) {
            (KernelKind::WendlandC2, 2) => 7.0 / (4.0 * PI),
            (KernelKind::WendlandC2, 3) => 21.0 / (16.0 * PI),
            (KernelKind::CubicSpline, 2) => 10.0 / (7.0 * PI),
            (KernelKind::CubicSpline, 3) => 1.0 / PI,
            _ => panic!("kernel dimension must be 2 or 3, got {dim}"),
        };
        Kernel {
            kind,
            h,
            norm: sigma / h.powi(dim as i32),
        }
    }

    /// Support radius (the kernel is zero at and beyond it).
    pub fn support(&self) -> f64 {
        2.0 * self.h
    }

    /// W(r).
    pub fn w(&self, r: f64) -> f64 {
        let q = r / self.h;
        self.norm
            * match self.kind {
                KernelKind::WendlandC2 => {
                    if q >= 2.0 {
                        0.0
                    } else {
                        let a = 1.0 - 0.5 * q;
                        a * a * a * a * (2.0 * q + 1.0)
                    }
                }
                KernelKind::CubicSpline => {
                    if q >= 2.0 {
                        0.0
                    } else if q >= 1.0 {
                        let a = 2.0 - q;
                        0.25 * a * a * a
                    } else {
                        1.0 - 1.5 * q * q + 0.75 * q * q * q
                    }
                }
            }
    }

    /// dW/dr (negative inside the support).
    pub fn dw(&self, r: f64) -> f64 {
        let q = r / self.h;
        self.norm / self.h
            * match self.kind {
                KernelKind::WendlandC2 => {
                    if q >= 2.0 {
                        0.0
                    } else {
                        let a = 1.0 - 0.5 * q;
                        -5.0 * q * a * a * a
                    }
                }
                KernelKind::CubicSpline => {
                    if q >= 2.0 {
                        0.0
                    } else if q >= 1.0 {
                        let a = 2.0 - q;
                        -0.75 * a * a
                    } else {
                        -3.0 * q + 2.25 * q * q
                    }
                }
            }
    }

    /// ∇_i W(r_ij) for r_ij = x_i − x_j with |r_ij| = r; zero at r = 0.
    #[inline]
    pub fn grad<const D: usize>(&self, rij: &Vector<D>, r: f64) -> Vector<D> {
        if r <= 0.0 {
            Vector::<D>::zeros()
        } else {
            rij * (self.dw(r) / r)
        }
    }

    /// The Morris (1997) / Shao & Lo (2003) Laplacian weight F_ij = r_ij·∇W_ij/(r_ij² + 0.01h²).
    /// With it ⟨∇²φ⟩_i = Σ_j 2 V_j (φ_i − φ_j) F_ij.
    #[inline]
    pub fn laplacian_weight(&self, r: f64) -> f64 {
        r * self.dw(r) / (r * r + 0.01 * self.h * self.h)
    }
}

#[cfg(test)]
mod tests;
