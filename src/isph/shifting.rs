//! Step 5 (optional): Fickian particle shifting of Lind, Xu, Stansby & Rogers (2012),
//! J. Comput. Phys. 231:1499, eqs. 8–10: δr_i = −A h |u_i| Δt ∇C_i with
//! ∇C_i = Σ_j V ∇W_ij (1 + 0.2 (W_ij/W(d₀))⁴); at the free surface only the tangential part
//! is kept; |δr| is capped at a fraction of d₀.

use super::{Neighborhood, Params};
use crate::config::model::Shifting;
use crate::Vector;
use rayon::prelude::*;

pub fn shift<const D: usize>(
    par: &Params<D>,
    cfg: &Shifting,
    nb: &Neighborhood<D>,
    vel: &[Vector<D>],
    surface: &[bool],
    dt: f64,
) -> Vec<Vector<D>> {
    let w0 = par.kernel.w(par.d0);
    let cap = cfg.max_fraction * par.d0;
    (0..nb.n_fluid)
        .into_par_iter()
        .map(|i| {
            let xi = nb.all_pos[i];
            let mut grad_c = Vector::<D>::zeros();
            for &j in nb.fluid.of(i) {
                let j = j as usize;
                if j == i {
                    continue;
                }
                let rij = par.periodic.displacement(&xi, &nb.all_pos[j]);
                let r = rij.norm();
                let tensile = 1.0 + 0.2 * (par.kernel.w(r) / w0).powi(4);
                grad_c += par.kernel.grad(&rij, r) * (par.volume * tensile);
            }
            let mut dr = grad_c * (-cfg.coefficient * par.kernel.h * vel[i].norm() * dt);
            if surface[i] && grad_c.norm() > 0.0 {
                let n = -grad_c.normalize();
                dr -= n * n.dot(&dr);
            }
            let len = dr.norm();
            if len > cap {
                dr *= cap / len;
            }
            dr
        })
        .collect()
}
