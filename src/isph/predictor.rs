//! Step 1 (DESIGN §2, paper eq. 14): u* = uⁿ + Δt (ν∇²uⁿ + g), the Laplacian in the Morris
//! (1997) form Σ_j V (ν_i + ν_j)(u_i − u_j) F_ij with F_ij = r_ij·∇W_ij/(r² + 0.01h²); wall
//! neighbours carry their β-mirrored velocity (eq. 12); with the wall law the no-slip jump takes
//! the log law's viscosity, the rest of the difference the slip wall's (isph::wall_law).

use super::wall_law::{wall_pair, WallShear};
use super::{Neighborhood, Params};
use crate::particles::WallSet;
use crate::Vector;
use rayon::prelude::*;

/// Returns u* and the largest explicit acceleration |ν∇²u + g| (for the Δt force limit).
pub fn predict<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    vel: &[Vector<D>],
    walls: &WallSet<D>,
    nu_t: &[f64],
    shear: Option<&WallShear<D>>,
    dt: f64,
) -> (Vec<Vector<D>>, f64) {
    let nf = nb.n_fluid;
    let acc: Vec<Vector<D>> = (0..nf)
        .into_par_iter()
        .map(|i| {
            let xi = nb.all_pos[i];
            let nu_i = par.nu + nu_t[i];
            let mut lap = Vector::<D>::zeros();
            if nu_i > 0.0 {
                for &j in nb.fluid.of(i) {
                    let j = j as usize;
                    if j == i {
                        continue;
                    }
                    let rij = par.periodic.displacement(&xi, &nb.all_pos[j]);
                    let f = par.kernel.laplacian_weight(rij.norm());
                    lap += if nb.is_wall(j) {
                        let w = j - nf;
                        let du = vel[i] - walls.vel_visc[w];
                        let weight = |nu: f64| par.volume * (nu + nu) * f;
                        let n = &walls.normal[w];
                        wall_pair(&du, n, nu_i, shear.map(|s| (s, i, w)), weight)
                    } else {
                        (vel[i] - vel[j]) * (par.volume * (nu_i + (par.nu + nu_t[j])) * f)
                    };
                }
            }
            lap + par.accel
        })
        .collect();
    let f_max = crate::reduce::max(nf, |i| acc[i].norm());
    let u_star = (0..nf).map(|i| vel[i] + acc[i] * dt).collect();
    (u_star, f_max)
}
