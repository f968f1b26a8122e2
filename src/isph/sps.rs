//! Sub-particle-scale eddy viscosity, the Smagorinsky closure of the turbulence stress τ in
//! eq. 2 (Gotoh, Shibahara & Sakai 2001; Shao & Gotoh 2005 for ISPH): ν_t = (C_s d₀)² |S|,
//! |S| = √(2 S:S), S the strain rate from the SPH velocity gradient
//! ∇u_i = Σ_j V (u_j − u_i) ⊗ ∇W_ij, wall neighbours carrying `wall_vel` (their viscous
//! velocity, or with the wall law their slip-mirrored one: isph::wall_law).

use super::wall_law::{self, WallShear};
use super::{Neighborhood, Params};
use crate::config::model::Turbulence;
use crate::particles::WallSet;
use crate::{Matrix, Vector};
use rayon::prelude::*;

/// The step's eddy viscosity of every fluid particle and, with the wall law, the walls' shear
/// (isph::wall_law), from the wall velocities `boundary::update_velocities` set (`vel_div`
/// holds the markers' fluid velocity then).
pub fn viscosities<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    vel: &[Vector<D>],
    walls: &WallSet<D>,
) -> (Vec<f64>, Option<WallShear<D>>) {
    if par.turbulence == Turbulence::None {
        return (vec![0.0; nb.n_fluid], None);
    }
    match wall_law::for_state(par, nb, walls, &walls.vel_div, vel) {
        None => (eddy_viscosity(par, nb, vel, &walls.vel_visc), None),
        Some(shear) => {
            let mut nu_t = shear.nu_sps.clone();
            shear.log_layer(par, nb, walls, &mut nu_t);
            (nu_t, Some(shear))
        }
    }
}

pub(super) fn eddy_viscosity<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    vel: &[Vector<D>],
    wall_vel: &[Vector<D>],
) -> Vec<f64> {
    let cs2 = (par.smagorinsky * par.d0).powi(2);
    (0..nb.n_fluid)
        .into_par_iter()
        .map(|i| {
            let xi = nb.all_pos[i];
            let mut g = Matrix::<D>::zeros();
            for &j in nb.fluid.of(i) {
                let j = j as usize;
                let rij = par.periodic.displacement(&xi, &nb.all_pos[j]);
                let r = rij.norm();
                let uj = if nb.is_wall(j) {
                    wall_vel[j - nb.n_fluid]
                } else {
                    vel[j]
                };
                g += (uj - vel[i]) * par.kernel.grad(&rij, r).transpose() * par.volume;
            }
            let s = (g + g.transpose()) * 0.5;
            cs2 * (2.0 * s.norm_squared()).sqrt()
        })
        .collect()
}
