//! Conventional fixed dummy particles, Adami, Hu & Adams (2012), J. Comput. Phys. 231:7057,
//! eqs. 22–27, adapted to the implicit solve so that the comparison is fair: the wall pressure is
//! an unknown of the same PPE with the row p_w − Σ_f w̃_wf p_f = ρ₀ (g − a_w)·Σ_f w̃_wf r_wf
//! (Shepard weights over fluid neighbours of the wall particle itself, r_wf = x_w − x_f); the
//! wall velocity is the same β-blend (eq. 12) of the extrapolated fluid velocity in the viscous
//! term, and the extrapolated velocity itself in the divergence, so that no-penetration is
//! imposed once, by the pressure row (DESIGN §2; with the wall's own velocity in the divergence
//! as well the still tank's slope came out 1.46 and it leaked by step 30).

use super::Row;
use crate::isph::{Neighborhood, Params};
use crate::particles::WallSet;
use crate::Vector;
use rayon::prelude::*;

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
            if walls.dry[w] {
                return (vec![(me, 1.0)], 0.0);
            }
            let xw = walls.pos[w];
            let mut entries = Vec::new();
            let mut sum = 0.0;
            let mut moment = Vector::<D>::zeros();
            for &j in nb.walls.of(w) {
                let j = j as usize;
                if nb.is_wall(j) {
                    continue;
                }
                let rwf = par.periodic.displacement(&xw, &nb.all_pos[j]);
                let wgt = par.volume * par.kernel.w(rwf.norm());
                if wgt > 0.0 {
                    entries.push((j as u32, wgt));
                    sum += wgt;
                    moment += rwf * wgt;
                }
            }
            for e in entries.iter_mut() {
                e.1 = -e.1 / sum;
            }
            entries.push((me, 1.0));
            let g_rel = par.accel - walls.wall_acc[w];
            (entries, par.rho0 * g_rel.dot(&(moment / sum)))
        })
        .collect()
}
