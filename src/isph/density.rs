//! Step 2 (DESIGN §2): density by kernel summation at the provisional positions, ρ*_i =
//! m Σ_j W_ij over fluid and wet wall particles, and the free-surface flag: ∇·r_i =
//! −Σ_j V r_ij·∇W_ij below a threshold (wet wall particles counted, so the fluid next to a
//! submerged wall is not flagged, while dry walls above the water line count as air so that
//! the water's edge at a wall is), or ρ*/ρ_ref below a threshold (the paper's set-up).

use super::{Neighborhood, Params};
use crate::config::model::FreeSurfaceRule;
use crate::particles::WallSet;
use rayon::prelude::*;

/// (ρ*, free-surface flags) of the fluid particles.
pub fn density_and_surface<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    walls: &WallSet<D>,
) -> (Vec<f64>, Vec<bool>) {
    (0..nb.n_fluid)
        .into_par_iter()
        .map(|i| {
            let xi = nb.all_pos[i];
            let (mut w, mut div) = (0.0, 0.0);
            for &j in nb.fluid.of(i) {
                let j = j as usize;
                if nb.is_wall(j) && walls.dry[j - nb.n_fluid] {
                    continue;
                }
                let r = par.periodic.displacement(&xi, &nb.all_pos[j]).norm();
                w += par.kernel.w(r);
                div -= r * par.kernel.dw(r);
            }
            let rho = par.mass * w;
            let div_r = par.volume * div;
            let surface = match par.free_surface.rule {
                FreeSurfaceRule::Divergence => div_r < par.free_surface.threshold,
                FreeSurfaceRule::Density => rho / par.rho_ref < par.free_surface.threshold,
            };
            (rho, surface)
        })
        .unzip()
}
