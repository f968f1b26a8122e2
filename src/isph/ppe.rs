//! Step 3 (paper eq. 4): the pressure Poisson equation
//!   ⟨∇²p⟩_i = ρ₀/Δt ⟨∇·u*⟩_i + α ρ₀ (ρ_ref,i − ρ*_i)/(ρ_ref,i Δt²),
//! with each particle's reference density ρ_ref,i (its initial summation density where the
//! kernel is truncated, DESIGN §2),
//! with the Morris/Shao–Lo Laplacian Σ_j 2V (p_i − p_j) F_ij, the divergence
//! ⟨∇·u*⟩_i = Σ_j V (u*_j − u*_i)·∇W_ij, p = 0 on free-surface particles, and the wall
//! pressures as unknowns with their boundary rows (implicit Neumann condition, eq. 16).
//! Unknown k is fluid k for k < n_fluid and wall k − n_fluid after.

use super::{Neighborhood, Params};
use crate::boundary::{self, Row};
use crate::particles::WallSet;
use crate::Vector;
use rayon::prelude::*;

pub struct Ppe {
    pub rows: Vec<Row>,
}

#[allow(clippy::too_many_arguments)]
pub fn assemble<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    u_star: &[Vector<D>],
    walls: &WallSet<D>,
    rho: &[f64],
    rho_ref: &[f64],
    grad_p: &[Vector<D>],
    surface: &[bool],
    alpha: f64,
    dt: f64,
) -> Ppe {
    let nf = nb.n_fluid;
    let pinned = if par.pin_pressure {
        (0..nf).find(|&i| !surface[i])
    } else {
        None
    };
    let mut rows: Vec<Row> = (0..nf)
        .into_par_iter()
        .map(|i| {
            if surface[i] || Some(i) == pinned {
                return (vec![(i as u32, 1.0)], 0.0);
            }
            let xi = nb.all_pos[i];
            let mut entries = Vec::with_capacity(nb.fluid.of(i).len());
            let mut diag = 0.0;
            let mut div = 0.0;
            let mut first_moment = Vector::<D>::zeros();
            let mut zeroth = Vector::<D>::zeros();
            let mut moment = crate::Matrix::<D>::zeros();
            let mut dgrad = crate::Matrix::<D>::zeros();
            for &j in nb.fluid.of(i) {
                let ju = j as usize;
                if ju == i || (nb.is_wall(ju) && walls.dry[ju - nf]) {
                    continue;
                }
                let rij = par.periodic.displacement(&xi, &nb.all_pos[ju]);
                let r = rij.norm();
                let c = 2.0 * par.volume * par.kernel.laplacian_weight(r);
                if c == 0.0 {
                    continue;
                }
                // Negated Laplacian row: positive diagonal, negative off-diagonals.
                diag -= c;
                entries.push((j, c));
                first_moment -= rij * c;
                let uj = if nb.is_wall(ju) {
                    walls.vel_div[ju - nf]
                } else {
                    u_star[ju]
                };
                let gw = par.kernel.grad(&rij, r);
                div += (uj - u_star[i]).dot(&gw);
                zeroth += gw;
                moment -= rij * gw.transpose();
                dgrad += (uj - u_star[i]) * gw.transpose();
            }
            entries.push((i as u32, diag));
            let div = if std::env::var("WD").is_ok() {
                let l = super::corrector::correction(&(moment * par.volume));
                (dgrad * l.transpose()).trace() * par.volume
            } else {
                par.volume * div
            };
            // First-order consistency: where the support is truncated (free surface, dry walls)
            // Σ_j 2V (p_i − p_j) F_ij = ∇²p − ∇p·Σ_j 2V x_ji F_ij + O(h); the first-moment term
            // is removed with the lagged gradient ∇pⁿ (Schwaiger 2008's correction, explicit),
            // so that a linear pressure field solves the discrete equation exactly.
            let consistency = par.rho0 * grad_p[i].dot(&first_moment);
            let truncated = (zeroth * par.volume * par.kernel.h).norm();
            let thr: f64 = std::env::var("WT").ok().and_then(|v| v.parse().ok()).unwrap_or(1e9);
            let alpha_i = if truncated > thr { 0.0 } else { alpha };
            let source = -consistency + par.rho0 / dt * div + alpha_i * par.rho0 * (1.0 - rho[i] / rho_ref[i]) / (dt * dt);
            (entries, -source)
        })
        .collect();
    rows.extend(boundary::pressure_rows(par, nb, walls, u_star, dt));
    Ppe { rows }
}
