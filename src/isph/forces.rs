//! Force of the fluid on the walls: the sum of the fluid–wall pair forces with the operators of
//! the corrector (symmetric pressure gradient) and the predictor (Morris viscosity), so that in
//! equilibrium the walls carry exactly the weight of the water (action = reaction per pair).
//! 2D forces are per unit width.

use super::{Neighborhood, Params};
use crate::particles::WallSet;
use crate::Vector;
use rayon::prelude::*;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WallForce<const D: usize> {
    pub pressure: Vector<D>,
    pub viscous: Vector<D>,
}

impl<const D: usize> WallForce<D> {
    pub fn total(&self) -> Vector<D> {
        self.pressure + self.viscous
    }
}

/// Force on the wall particles selected by `select(w)`; `p` holds fluid then wall pressures.
pub fn wall_forces<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    p: &[f64],
    vel: &[Vector<D>],
    walls: &WallSet<D>,
    nu_t: &[f64],
    select: impl Fn(usize) -> bool + Sync,
) -> WallForce<D> {
    let nf = nb.n_fluid;
    let m = par.mass;
    let per_particle = |i: usize| {
        let xi = nb.all_pos[i];
        let mut fp = Vector::<D>::zeros();
        let mut fv = Vector::<D>::zeros();
        for &j in nb.fluid.of(i) {
            let j = j as usize;
            if !nb.is_wall(j) || !select(j - nf) {
                continue;
            }
            let rij = par.periodic.displacement(&xi, &nb.all_pos[j]);
            let r = rij.norm();
            // Fluid i feels −m V (p_i + p_j)/ρ₀ ∇W_ij; the wall feels the opposite.
            fp += par.kernel.grad(&rij, r) * (m * par.volume * (p[i] + p[j]) / par.rho0);
            let nu = par.nu + nu_t[i];
            let f = par.kernel.laplacian_weight(r);
            fv -= (vel[i] - walls.vel_visc[j - nf]) * (m * par.volume * 2.0 * nu * f);
        }
        [fp, fv]
    };
    let parts: Vec<[Vector<D>; 2]> = (0..nf).into_par_iter().map(per_particle).collect();
    let fp = crate::reduce::sum_vec(nf, |i| parts[i][0]);
    let fv = crate::reduce::sum_vec(nf, |i| parts[i][1]);
    WallForce {
        pressure: fp,
        viscous: fv,
    }
}
