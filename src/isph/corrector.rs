//! Step 4 (DESIGN §2): u^{n+1} = u* − Δt/ρ₀ ∇p^{n+1} (1/ρ_s for a PMS body's particles, paper
//! §5.1), with the pressure gradient over fluid
//! and wet wall neighbours (dry walls are air, like the space above a free surface) in the
//! symmetric, difference or kernel-corrected difference form.

use super::{GradientForm, Neighborhood, Params};
use crate::particles::WallSet;
use crate::{Matrix, Vector};
use rayon::prelude::*;

/// ∇p_i/ρ_i for every fluid particle (ρ₀ for water); `p` holds fluid then wall pressures.
pub fn pressure_accel<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    p: &[f64],
    walls: &WallSet<D>,
) -> Vec<Vector<D>> {
    (0..nb.n_fluid)
        .into_par_iter()
        .map(|i| {
            let xi = nb.all_pos[i];
            let mut g = Vector::<D>::zeros();
            let mut m = Matrix::<D>::zeros();
            for &j in nb.fluid.of(i) {
                let j = j as usize;
                if !in_gradient(par, nb, walls, i, j) {
                    continue;
                }
                let rij = par.periodic.displacement(&xi, &nb.all_pos[j]);
                let s = match par.gradient {
                    GradientForm::Symmetric => p[i] + p[j],
                    GradientForm::Difference | GradientForm::Corrected => p[j] - p[i],
                };
                let gw = par.kernel.grad(&rij, rij.norm());
                g += gw * s;
                m -= rij * gw.transpose();
            }
            let g = g * par.volume;
            let l = if par.gradient == GradientForm::Corrected {
                correction(&(m * par.volume))
            } else {
                Matrix::<D>::identity()
            };
            l * g / nb.rho(par, i)
        })
        .collect()
}

/// Whether neighbour j enters the pressure gradient of fluid particle i: fluid, and walls
/// that bear the water (dry walls are air).
pub(super) fn in_gradient<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    walls: &WallSet<D>,
    i: usize,
    j: usize,
) -> bool {
    j != i && (!nb.is_wall(j) || walls.bears(j - nb.n_fluid, par.bear_hold))
}

/// L = M⁻¹ for the moment matrix M = Σ_j V x_ji ⊗ ∇W_ij (M = I on a full lattice); the identity
/// where M is too ill-conditioned to invert (a particle with very few neighbours).
fn correction<const D: usize>(m: &Matrix<D>) -> Matrix<D> {
    crate::linalg::small::inverse(m, 0.1).unwrap_or_else(Matrix::<D>::identity)
}
