//! Virtual markers (paper §3): each wall particle w has a marker x_v = x_w + 2 d n̂ mirrored
//! across the wall surface; velocity and pressure at the marker are normalised SPH
//! interpolations (eqs. 6–8), and the wall particle takes
//! - the β-blend of the mirrored (slip) and point-reflected (no-slip) marker velocity (eq. 12)
//!   in the viscous term, and the unmirrored marker velocity in the divergence of the PPE
//!   source, so that no-penetration is imposed once, by the Neumann row (DESIGN §2);
//! - the pressure of the Neumann condition (eqs. 15–16). With n̂ pointing into the fluid and
//!   the wall particle a distance 2d behind its marker, ∂p/∂n̂ = ρ₀ f·n̂ reads
//!   p_w = p_v − 2dρ₀ f_v·n̂ (DESIGN §2: under a floor f·n̂ = −g, so p_w = p_v + 2dρ₀g).
//!   We take f_v·n̂ = (u*_v − uⁿ_v)·n̂/Δt (the marker's ν∇²u + g, the paper's f) plus
//!   min(0, (uⁿ_v − u_wall)·n̂ + ε)/Δt: the normal velocity of water still moving into the wall
//!   (beyond a small dead band ε), which is zero when eq. 13 holds and keeps it enforced after
//!   an impact; water moving away from the wall is not sucked back (the wall is not a bond).
//!   The term acts on the first layer only (d < d₀), whose marker lies d₀/2 out, where water
//!   moving into the wall is penetration; on a moving wall it is two-sided and without the dead
//!   band, (uⁿ_v − u_wall)·n̂/Δt: with a_w it makes the jump ρ₀ (u*_v − v_wall^{n+1})·n̂/Δt,
//!   the Neumann condition of the projection, so the water follows the wall's normal velocity
//!   itself, not only its change (a box started spinning lost no spin to the water at its
//!   first step, and the water it swept was only squeezed). Deeper layers have none: their
//!   markers lie 3d₀/2 and 5d₀/2 (a thin part's ghosts up to 6d₀) into the water, where the
//!   flow's normal velocity is not the wall's and is no penetration, and a one-step stop there,
//!   multiplied by 2d, is a pressure the flow does not have. On a stagnation flow p is even
//!   about the wall (∂p/∂n̂ = 0 on it), so the jump of a deeper layer is zero: with the term, a
//!   jet turned by a plate loaded it 12 % (pairs) and 15 % (surface integral) under the
//!   momentum the water lost at 10 particles across the jet, without it 3.6 and 4.6 %
//!   (tests/jet_on_plate.rs); on a moving girder it gave spikes of 1.5 MN/m in single
//!   steps as the surge reached it, against about 0.3 MN/m without (ARCHITECTURE.md, "Moving
//!   bodies"; two-sided on all layers the spun pivoted box's |ω| grew from 0.018 to 0.14 rad/s
//!   in 2 s).
//!
//! p_v is interpolated over fluid *and* wet wall neighbours, the wall pressures being unknowns
//! of the same solve: a Shepard sum over fluid alone is biased towards the interior and lowers
//! the hydrostatic gradient by about 20 % (DESIGN §2). The weights are those of eq. 7 corrected
//! to first order (moving least squares, exact for a linear field), because near the free
//! surface the support is truncated and the plain normalised sum is biased towards the deeper,
//! higher-pressure particles; where the moment matrix is ill-conditioned they fall back to eq. 7.

use super::{shepard_fluid, Row};
use crate::isph::{Neighborhood, Params};
use crate::particles::WallSet;
use crate::{Matrix, Vector};
use rayon::prelude::*;

/// Eq. 12: v'_w = β M v + (1 − β) R v with M = I − 2 n nᵀ (eq. 10) and R = −I (eq. 11),
/// applied to the velocity relative to the wall.
pub fn mirror_velocity<const D: usize>(v: &Vector<D>, n: &Vector<D>, beta: f64) -> Vector<D> {
    let m = Matrix::<D>::identity() - n * n.transpose() * 2.0;
    m * v * beta - v * (1.0 - beta)
}

/// f_v of every marker (DESIGN §2): ν∇²u + g interpolated at the marker, plus the normal
/// velocity of water still moving into the wall beyond a dead band, over Δt (see the module
/// documentation).
pub fn marker_accel<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    walls: &WallSet<D>,
    u_n: &[Vector<D>],
    u_star: &[Vector<D>],
    dt: f64,
) -> Vec<Vector<D>> {
    (0..walls.len())
        .into_par_iter()
        .map(|w| {
            let xv = walls.marker[w];
            let uw = walls.wall_vel[w];
            let n = walls.normal[w];
            let us = shepard_fluid(par, nb, &xv, w, u_star).0.unwrap_or(uw);
            let un = shepard_fluid(par, nb, &xv, w, u_n).0.unwrap_or(uw);
            // A wall is moving when it has a velocity or an acceleration (as in contact.rs).
            let relative = (un - uw).dot(&n);
            let moving = uw != Vector::<D>::zeros() || walls.wall_acc[w] != Vector::<D>::zeros();
            let first_layer = walls.dist[w] < par.d0;
            let approach = match (moving, first_layer) {
                (_, false) => 0.0,
                (true, true) => relative,
                (false, true) => (relative + APPROACH_DEADBAND * par.kernel.h / dt).min(0.0),
            };
            (us - un) / dt + n * (approach / dt)
        })
        .collect()
}

pub(super) fn pressure_rows<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    walls: &WallSet<D>,
) -> Vec<Row> {
    let nf = nb.n_fluid;
    (0..walls.len())
        .into_par_iter()
        .map(|w| {
            let me = (nf + w) as u32;
            // A moving wall carries its acceleration into the condition: ∂p/∂n̂ = ρ₀ (f − a_w)·n̂.
            let f = walls.f_marker[w] - walls.wall_acc[w];
            let jump = |rho: f64| -2.0 * walls.dist[w] * rho * f.dot(&walls.normal[w]);
            if walls.dry[w] {
                // Above the water line p_v is atmospheric: only the Neumann jump remains, which
                // is zero on a side wall and holds a thin film or a falling jet off a floor.
                return (vec![(me, 1.0)], jump(par.rho0));
            }
            let mut entries = mls_weights(par, nb, walls, &walls.marker[w], w);
            // ρ at the marker: ρ₀, or interpolated where a PMS body's particles are read.
            let rho = if nb.density.is_empty() {
                par.rho0
            } else {
                entries
                    .iter()
                    .map(|&(j, wt)| wt * nb.rho(par, j as usize))
                    .sum()
            };
            // Row: p_w − Σ_j w_vj p_j = −2dρ₀ f_v·n̂ (eqs. 6, 16).
            for e in entries.iter_mut() {
                e.1 = -e.1;
            }
            entries.push((me, 1.0));
            (entries, jump(rho))
        })
        .collect()
}

/// Interpolation weights at x_v over fluid and wet wall neighbours: Shepard weights w̃_j
/// (eq. 7) with the linear MLS correction w_j = w̃_j [1 − r̄ᵀ C⁻¹ (r_j − r̄)], r_j = x_j − x_v,
/// r̄ = Σ w̃_j r_j, C = Σ w̃_j (r_j − r̄)(r_j − r̄)ᵀ, so that Σ w_j = 1 and Σ w_j r_j = 0.
fn mls_weights<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    walls: &WallSet<D>,
    xv: &Vector<D>,
    w: usize,
) -> Vec<(u32, f64)> {
    let nf = nb.n_fluid;
    let mut pts: Vec<(u32, f64, Vector<D>)> = Vec::with_capacity(nb.walls.of(w).len());
    let mut sum = 0.0;
    for &j in nb.walls.of(w) {
        let ju = j as usize;
        if ju >= nf && walls.dry[ju - nf] {
            continue;
        }
        let r = par.periodic.displacement(&nb.all_pos[ju], xv);
        let wgt = par.kernel.w(r.norm());
        if wgt > 0.0 {
            pts.push((j, wgt, r));
            sum += wgt;
        }
    }
    let mut mean = Vector::<D>::zeros();
    for p in pts.iter_mut() {
        p.1 /= sum;
        mean += p.2 * p.1;
    }
    let mut c = Matrix::<D>::zeros();
    for (_, wt, r) in &pts {
        let d = r - mean;
        c += d * d.transpose() * *wt;
    }
    let h2 = par.kernel.h * par.kernel.h;
    let corr = crate::linalg::small::inverse(&(c / h2), MLS_MIN_DET).map(|ci| ci / h2);
    pts.into_iter()
        .map(|(j, wt, r)| match &corr {
            Some(ci) => (j, wt * (1.0 - mean.dot(&(ci * (r - mean))))),
            None => (j, wt),
        })
        .collect()
}

/// Normal speeds towards the wall below this fraction of h/Δt are left to the divergence-free
/// flow: without the dead band the one-sided impact term rectifies velocity noise into a steady
/// push off every wall (measured in the periodic channel); an impact (metres per second against
/// h/Δt of tens) is far above it.
const APPROACH_DEADBAND: f64 = 0.01;

/// Smallest det(C/h²) for which the first-order correction is used (a full support gives
/// about 0.076 in 2D with Wendland C2 at h = 1.5 d₀; neighbours on a line only give ~0).
const MLS_MIN_DET: f64 = 1e-3;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mirror_limits_are_slip_and_no_slip() {
        let n = Vector::<2>::new(0.0, 1.0);
        let v = Vector::<2>::new(2.0, -1.0);
        // β = 1: tangential kept, normal reversed (eq. 9).
        assert_eq!(mirror_velocity(&v, &n, 1.0), Vector::<2>::new(2.0, 1.0));
        // β = 0: point reflection (eq. 11).
        assert_eq!(mirror_velocity(&v, &n, 0.0), Vector::<2>::new(-2.0, 1.0));
        // The normal component is always reversed; the tangential scales as 2β − 1.
        let m = mirror_velocity(&v, &n, 0.8);
        assert!((m - Vector::<2>::new(2.0 * 0.6, 1.0)).norm() < 1e-15);
    }
}
