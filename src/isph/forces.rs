//! Force of the fluid on each solid (DESIGN §2): the fluid–wall pair forces summed over the
//! solid's wall particles, with their moment about the solid's centre. Pressure pairs in the
//! symmetric form −m V (p_i + p_j)/ρ₀ ∇W_ij over the neighbours the corrector's gradient sums
//! over (wet walls), so action equals reaction per pair; the corrector's own form (the
//! kernel-corrected difference, ARCHITECTURE departure 2) has no pair decomposition that
//! gives the force on a body: its pairs carry p_j − p_i, so a uniform pressure around a
//! body would push it with nothing (a submerged box got −0.20 ρgV). Viscous pairs
//! with the predictor's Morris operator. 2D forces and moments are per unit width.

use super::corrector::in_gradient;
use super::{Neighborhood, Params};
use crate::particles::WallSet;
use crate::Vector;
use rayon::prelude::*;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WallForce<const D: usize> {
    pub pressure: Vector<D>,
    pub viscous: Vector<D>,
    /// Moment of the total force about the solid's centre: (M_x, M_y, M_z); in 2D (x–z plane)
    /// only M_y = r_z F_x − r_x F_z, positive turning +z towards +x.
    pub moment: [f64; 3],
}

impl<const D: usize> WallForce<D> {
    pub fn total(&self) -> Vector<D> {
        self.pressure + self.viscous
    }
}

/// r × F in 3D; in the x–z plane (components 0 and 1) the y component, r_z F_x − r_x F_z.
pub fn moment<const D: usize>(r: &Vector<D>, f: &Vector<D>) -> [f64; 3] {
    if D == 2 {
        [0.0, r[1] * f[0] - r[0] * f[1], 0.0]
    } else {
        [
            r[1] * f[2] - r[2] * f[1],
            r[2] * f[0] - r[0] * f[2],
            r[0] * f[1] - r[1] * f[0],
        ]
    }
}

/// κ: the symmetric pressure pairs of a uniform pressure p across a flat face of the lattice
/// push with κ p per unit area, not p (the lattice sums of W and ∇W differ from the
/// continuum's: κ = 0.9923 for Wendland C2, h = 1.5 d₀, in 2D; the still box got 0.9923 ρgV
/// before this normalisation). The pressure pair force is divided by κ, so it is exact for a
/// uniform and, by the symmetry of the pairs about the face, a linear pressure on flat faces.
/// Computed once, into `Params::face_flux`.
pub fn lattice_face_flux<const D: usize>(par: &Params<D>) -> f64 {
    let n = (par.radius / par.d0).ceil() as i64 + 1;
    let lateral = (2 * n + 1).pow(D as u32 - 1);
    let mut sum = 0.0;
    for l in 0..lateral {
        // Lateral lattice offset of the fluid point, in −n..=n on each of the D − 1 axes.
        let mut x = Vector::<D>::zeros();
        let mut rest = l;
        for axis in 0..D - 1 {
            x[axis] = ((rest % (2 * n + 1)) - n) as f64 * par.d0;
            rest /= 2 * n + 1;
        }
        for k in 0..n {
            for m in 0..n {
                x[D - 1] = (k + m + 1) as f64 * par.d0;
                let g = par.kernel.grad(&x, x.norm());
                sum -= g[D - 1] * 2.0 * par.mass * par.volume / par.rho0;
            }
        }
    }
    sum / par.d0.powi(D as i32 - 1)
}

/// The pressure pairs' part of a body's load, split by the wall particle's marker: wet, or dry
/// (a wall the water only presses on, `WallSet::bears`, e.g. under a surge's first droplets).
/// Each is (force, moment about the centre).
#[derive(Debug, Clone, Copy)]
pub struct PressurePairs<const D: usize> {
    pub wet: (Vector<D>, [f64; 3]),
    pub dry: (Vector<D>, [f64; 3]),
}

/// Forces on the wall particles of solid `body`, moments about `centre`, and the pressure
/// pairs' part of them (a moving body replaces the wet part by the surface integral at its
/// face, coupling::face); `p` holds fluid then wall pressures, `vel_visc` the walls' viscous
/// velocities to pair with the fluid's `vel`, `shear` the wall law's (wall_law).
#[allow(clippy::too_many_arguments)]
pub fn wall_forces<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    p: &[f64],
    vel: &[Vector<D>],
    walls: &WallSet<D>,
    vel_visc: &[Vector<D>],
    nu_t: &[f64],
    shear: Option<&super::wall_law::WallShear<D>>,
    body: u16,
    centre: &Vector<D>,
) -> (WallForce<D>, PressurePairs<D>) {
    let nf = nb.n_fluid;
    let of_body = |j: usize| nb.is_wall(j) && walls.solid[j - nf] == body;
    // Per fluid particle: F_p on wet walls, F_p on dry walls, F_v (D components each), then
    // the moments of the three.
    const N: usize = 18;
    let per_particle = |i: usize| {
        let mut out = [0.0; N];
        if !nb.fluid.of(i).iter().any(|&j| of_body(j as usize)) {
            return out;
        }
        let xi = nb.all_pos[i];
        let mut f = [Vector::<D>::zeros(); 3];
        let mut mom = [[0.0; 3]; 3];
        let mut add = |part: usize, j: usize, pair: &Vector<D>| {
            f[part] += pair;
            let m = moment(&(nb.all_pos[j] - centre), pair);
            (0..3).for_each(|k| mom[part][k] += m[k]);
        };
        for &j in nb.fluid.of(i) {
            let j = j as usize;
            if !of_body(j) {
                continue;
            }
            let rij = par.periodic.displacement(&xi, &nb.all_pos[j]);
            let r = rij.norm();
            if in_gradient(par, nb, walls, i, j) {
                // Fluid i feels −m V (p_i + p_j)/ρ₀ ∇W_ij; the wall the opposite.
                let pair =
                    par.kernel.grad(&rij, r) * (par.mass * par.volume * (p[i] + p[j]) / par.rho0);
                add(usize::from(walls.dry[j - nf]), j, &pair);
            }
            let w = j - nf;
            let du = vel[i] - vel_visc[w];
            let lap = par.kernel.laplacian_weight(r);
            let law = shear.map(|s| (s, i, w));
            let weight = |nu: f64| par.mass * par.volume * 2.0 * nu * lap;
            let pair =
                -super::wall_law::wall_pair(&du, &walls.normal[w], par.nu + nu_t[i], law, weight);
            add(2, j, &pair);
        }
        for part in 0..3 {
            out[part * D..(part + 1) * D].copy_from_slice(f[part].as_slice());
            out[9 + 3 * part..12 + 3 * part].copy_from_slice(&mom[part]);
        }
        out
    };
    let parts: Vec<[f64; N]> = (0..nf).into_par_iter().map(per_particle).collect();
    let sum = |k: usize| crate::reduce::sum(nf, |i| parts[i][k]);
    let flux = par.face_flux;
    let force = |part: usize| Vector::<D>::from_fn(|k, _| sum(part * D + k));
    let moment_of = |part: usize| [0, 1, 2].map(|k| sum(9 + 3 * part + k));
    let scaled = |part: usize| (force(part) / flux, moment_of(part).map(|m| m / flux));
    let (wet, dry) = (scaled(0), scaled(1));
    let viscous_moment = moment_of(2);
    (
        WallForce {
            pressure: wet.0 + dry.0,
            viscous: force(2),
            moment: [0, 1, 2].map(|k| wet.1[k] + dry.1[k] + viscous_moment[k]),
        },
        PressurePairs { wet, dry },
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::load_case;

    /// κ from its two lattice factors: 2D Wendland C2 at h = 1.5 d₀ has Σ V₀∇W flux 0.99740
    /// across a flat face (a direct sum) over the lattice kernel sum 1.00514.
    #[test]
    fn lattice_face_flux_of_the_default_kernel() {
        let case = load_case(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/hydrostatic_2d.yaml"),
            &[],
        )
        .unwrap();
        let par = Params::<2>::from_case(&case);
        let kappa = lattice_face_flux(&par);
        assert!((kappa - 0.99740 / 1.00514).abs() < 2e-5, "{kappa}");
    }

    #[test]
    fn moment_is_r_cross_f_and_its_y_component_in_the_xz_plane() {
        let m3 = moment(
            &Vector::<3>::new(1.0, 0.0, 2.0),
            &Vector::<3>::new(3.0, 0.0, 0.0),
        );
        assert_eq!(m3, [0.0, 6.0, 0.0]);
        let m2 = moment(&Vector::<2>::new(1.0, 2.0), &Vector::<2>::new(3.0, 0.0));
        assert_eq!(m2, [0.0, 6.0, 0.0]);
    }
}
