//! The log-law wall function (`simulate.wall_model: log_law`): the no-slip part of a wall's
//! shear from the smooth-wall log law instead of from the fluid's viscosity.
//!
//! Without it a no-slip wall acts through the SPS viscosity its mirrored velocity's jump
//! makes, ν_t ≈ C_s² d₀ U, so the retarded layer thins with d₀ and β's effect vanishes under
//! refinement (ARCHITECTURE.md, "β's effect vanishes under refinement"). With it:
//! - Each wall particle w reads the log law at its marker: the marker's tangential velocity
//!   u_t relative to the wall, at the distance y that velocity stands for (`sampled_distance`),
//!   gives the friction velocity u_τ of u_t/u_τ = ln(E y u_τ/ν)/κ (κ = 0.41, E = 9.8: Launder
//!   & Spalding 1974), or of the viscous sublayer u_t = u_τ² y/ν below y⁺ = 11.53, where the
//!   two meet; and ν_w = u_τ² d/u_t, d the marker's distance to the wall, is the viscosity
//!   that carries that shear over d (OpenFOAM's `nutUWallFunction` does the same for a cell).
//! - The wall's viscous velocity of eq. 12 differs from the slip (mirrored) one by the
//!   no-slip jump J = −2(1 − β) u_t t̂. A pair of fluid i with wall w splits its velocity
//!   difference Δu into the jump and S = Δu + J, the difference to the slip wall: the jump
//!   takes ν_w, S's normal part the fluid's ν + ν_t, and S's tangential part ν plus the SPS
//!   viscosity without the log layer's floor (below), so that at β = 1 the law is the paper's
//!   slip wall. On a lattice the jump term of the pair of a fluid row at y = a and a wall
//!   layer whose marker is at y = b is then 2ν_w · 2(1 − β)u_t = 4(1 − β) u_τ² b whatever
//!   the velocities; the reflection symmetry of
//!   the two lattices pairs it with the row at b and the layer at a, and Σ_pairs 2(a + b) S_ab
//!   (S_ab the pair weights) is the unit shear of a linear profile: a log-law profile, on which
//!   every marker reads the same u_τ, loads the wall with ρ (1 − β) u_τ² per unit area
//!   (tests/wall_law.rs).
//!   The slip part's tangential terms of mirrored pairs cancel only where both particles of a
//!   pair have the same viscosity and the marker reads the velocity at its own point. With the
//!   log layer's ν_t, growing with y, and the marker's Shepard velocity biased outwards by the
//!   wall-cut support, they loaded a plate under a log-law profile 10.6 % under the law's
//!   shear; with the SPS viscosity 0.6 % of ρu_τ² (tests/wall_law.rs). With the molecular ν
//!   alone that part vanishes, but the bore at d₀ = 0.02 then stops on compression at the
//!   girder (0.48 s): the slip part's SPS damping of the particles beside the wall is kept.
//! - β scales the wall's stress to (1 − β)u_τ², the stress of a friction velocity
//!   √(1−β) u_τ; a fluid particle beside a wall has at least the eddy viscosity of a log layer
//!   of that friction velocity, κ √(1−β) u_τ y at its own wall distance y (Prandtl's mixing
//!   length κ y), u_τ of its nearest wall particle. (At 0 < β < 1 the marker's reading of the
//!   law assumes the full u_τ's profile: β is a blend, not a wall of its own.) Its SPS strain
//!   is taken with the walls' slip-mirrored velocity, without the no-slip jump that the wall
//!   law replaces.

use super::{Neighborhood, Params};
use crate::particles::WallSet;
use crate::Vector;
use rayon::prelude::*;

/// von Kármán's constant.
pub const KAPPA: f64 = 0.41;
/// The log law's constant of a smooth wall.
pub const E_SMOOTH: f64 = 9.8;
/// Wall distances below this fraction of d₀ count as this (a particle pressed onto the wall
/// has no log layer under it).
const Y_MIN: f64 = 0.1;

/// y⁺ where the viscous sublayer u⁺ = y⁺ meets the log law u⁺ = ln(E y⁺)/κ (11.53), by
/// fixed-point iteration (a contraction there: its slope is 1/(κ y⁺) ≈ 0.2).
pub fn y_plus_laminar() -> f64 {
    (0..40).fold(11.0, |y: f64, _| (E_SMOOTH * y).ln() / KAPPA)
}

/// u_τ of a smooth wall for a speed u_t at a distance y, kinematic viscosity ν.
pub fn friction_velocity(u_t: f64, y: f64, nu: f64) -> f64 {
    if u_t <= 0.0 {
        return 0.0;
    }
    let reynolds = u_t * y / nu;
    if reynolds <= y_plus_laminar().powi(2) {
        return (nu * u_t / y).sqrt();
    }
    // Newton on f(u) = u ln(c u)/κ − u_t, increasing and convex where c u > 1, from
    // u = κ u_t, where f = u_t (ln(c κ u_t) − 1) > 0 in the log regime: monotone convergence.
    let c = E_SMOOTH * y / nu;
    let mut u = KAPPA * u_t;
    for _ in 0..100 {
        let l = (c * u).ln();
        let step = (u * l / KAPPA - u_t) / ((l + 1.0) / KAPPA);
        u -= step;
        if step.abs() <= 1e-14 * u {
            break;
        }
    }
    u
}

/// The wall law's shear of every wall particle: its no-slip jump J and viscosity ν_w.
#[derive(Debug, Clone)]
pub struct WallShear<const D: usize> {
    /// J = −2(1 − β) u_t t̂: the viscous velocity of eq. 12 minus the slip-mirrored one.
    pub jump: Vec<Vector<D>>,
    /// ν_w = u_τ² d/u_t, d the marker's distance to the wall (about ν in the viscous
    /// sublayer, ν at rest).
    pub nu: Vec<f64>,
    /// u_τ at the marker.
    pub u_tau: Vec<f64>,
    /// The fluid's molecular ν.
    pub nu_fluid: f64,
    /// Each fluid particle's SPS eddy viscosity of the slip-mirrored walls, before the log
    /// layer's floor: with ν it carries the tangential slip part of the wall pairs.
    pub nu_sps: Vec<f64>,
}

/// The wall law's shear of the fluid velocities `vel` (None without the law), `probe` the
/// fluid velocity at each wall particle's marker (boundary::probe_velocities).
pub fn for_state<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    walls: &WallSet<D>,
    probe: &[Vector<D>],
    vel: &[Vector<D>],
) -> Option<WallShear<D>> {
    par.wall_law.then(|| {
        let slip = crate::boundary::slip_velocities(walls, probe);
        let nu_sps = super::sps::eddy_viscosity(par, nb, vel, &slip);
        WallShear::new(par, nb, walls, probe, nu_sps)
    })
}

impl<const D: usize> WallShear<D> {
    /// From the fluid velocity at every wall particle's marker (`probe`, the fluid-only
    /// Shepard average of boundary::shepard_fluid).
    pub fn new(
        par: &Params<D>,
        nb: &Neighborhood<D>,
        walls: &WallSet<D>,
        probe: &[Vector<D>],
        nu_sps: Vec<f64>,
    ) -> Self {
        let per_wall: Vec<(Vector<D>, f64, f64)> = (0..walls.len())
            .into_par_iter()
            .map(|w| {
                let n = walls.normal[w];
                let rel = probe[w] - walls.wall_vel[w];
                let tangential = rel - n * rel.dot(&n);
                let u_t = tangential.norm();
                let u_tau = friction_velocity(u_t, sampled_distance(par, nb, walls, w), par.nu);
                let nu = if u_t > 0.0 {
                    u_tau * u_tau * walls.dist[w] / u_t
                } else {
                    par.nu
                };
                (tangential * (-2.0 * (1.0 - par.beta)), nu, u_tau)
            })
            .collect();
        WallShear {
            jump: per_wall.iter().map(|p| p.0).collect(),
            nu: per_wall.iter().map(|p| p.1).collect(),
            u_tau: per_wall.iter().map(|p| p.2).collect(),
            nu_fluid: par.nu,
            nu_sps,
        }
    }

    /// The largest ν_w (for the viscous Δt limit).
    pub fn max_nu(&self) -> f64 {
        crate::reduce::max(self.nu.len(), |w| self.nu[w])
    }

    /// Raise the eddy viscosity of the fluid particles beside a wall to the log layer's
    /// κ √(1−β) u_τ y: y the particle's distance to the surface of its nearest wall particle.
    pub fn log_layer(
        &self,
        par: &Params<D>,
        nb: &Neighborhood<D>,
        walls: &WallSet<D>,
        nu_t: &mut [f64],
    ) {
        let slip = (1.0 - par.beta).sqrt();
        nu_t.par_iter_mut().enumerate().for_each(|(i, nu)| {
            let xi = nb.all_pos[i];
            let nearest = nb
                .fluid
                .of(i)
                .iter()
                .map(|&j| j as usize)
                .filter(|&j| nb.is_wall(j))
                .map(|j| {
                    (
                        par.periodic.displacement(&xi, &nb.all_pos[j]),
                        j - nb.n_fluid,
                    )
                })
                .min_by(|a, b| a.0.norm_squared().total_cmp(&b.0.norm_squared()));
            if let Some((rij, w)) = nearest {
                let y = (rij.dot(&walls.normal[w]) - walls.dist[w]).max(Y_MIN * par.d0);
                *nu = nu.max(KAPPA * slip * self.u_tau[w] * y);
            }
        });
    }
}

/// The wall distance the velocity at wall particle w's marker stands for. That velocity is the
/// fluid-only Shepard average of its neighbours' (boundary::shepard_fluid), and the average of
/// the log law u_τ/κ ln(E y u_τ/ν) over them is the log law at exp⟨ln y⟩: the same Shepard
/// average of the neighbours' distances to the wall's surface, taken geometrically. Beside the
/// wall the support is cut by it, so this lies further out than the marker: read at the
/// marker's own distance d₀/2 the first layer's u_τ gave a plate under a log-law profile
/// 3.3 % too much shear at d₀ = 1/30, read at the arithmetic mean 5.0 % too little
/// (tests/wall_law.rs).
fn sampled_distance<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    walls: &WallSet<D>,
    w: usize,
) -> f64 {
    let (n, marker) = (walls.normal[w], walls.marker[w]);
    let (mut sum, mut weight) = (0.0, 0.0);
    for &j in nb.walls.of(w) {
        let j = j as usize;
        if nb.is_wall(j) {
            continue;
        }
        let rel = par.periodic.displacement(&nb.all_pos[j], &marker);
        let wgt = par.kernel.w(rel.norm());
        let y = (walls.dist[w] + rel.dot(&n)).max(Y_MIN * par.d0);
        sum += wgt * y.ln();
        weight += wgt;
    }
    if weight > 0.0 {
        (sum / weight).exp()
    } else {
        walls.dist[w].max(Y_MIN * par.d0)
    }
}

/// The viscous pair of fluid particle i (viscosity ν_i) and wall particle w, Δu = u_i − u_w,
/// where `weight(ν)` is the pair's factor on a velocity difference at viscosity ν (2ν and the
/// kernel's): Δu weight(ν_i) (Morris 1997 with ν_w = ν_i across a wall), or with the wall law,
/// S = Δu + J the difference to the slip wall and S_n = (S·n̂)n̂ its normal part,
/// S_n weight(ν_i) + (S − S_n) weight(ν + ν_sps,i) − J weight(ν_w) (module documentation);
/// `law` names the shear, i and w, `n` is w's normal.
pub fn wall_pair<const D: usize>(
    du: &Vector<D>,
    n: &Vector<D>,
    nu_i: f64,
    law: Option<(&WallShear<D>, usize, usize)>,
    weight: impl Fn(f64) -> f64,
) -> Vector<D> {
    match law {
        None => du * weight(nu_i),
        Some((shear, i, w)) => {
            let jump = shear.jump[w];
            let slip = du + jump;
            let normal = n * slip.dot(n);
            normal * weight(nu_i) + (slip - normal) * weight(shear.nu_fluid + shear.nu_sps[i])
                - jump * weight(shear.nu[w])
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sublayer_meets_the_log_law_at_11_53() {
        let y = y_plus_laminar();
        assert!((y - 11.53).abs() < 0.01, "{y}");
        assert!((y - (E_SMOOTH * y).ln() / KAPPA).abs() < 1e-12);
    }

    /// u_τ satisfies the law it solves, on both sides of y⁺ = 11.53, and is continuous there.
    #[test]
    fn friction_velocity_solves_the_law() {
        let nu = 1e-6;
        for (u_t, y) in [(2.3, 0.01), (0.5, 0.0025), (10.0, 0.5), (1e-3, 1e-3)] {
            let u = friction_velocity(u_t, y, nu);
            let y_plus = y * u / nu;
            let u_plus = u_t / u;
            let law = if y_plus > y_plus_laminar() {
                (E_SMOOTH * y_plus).ln() / KAPPA
            } else {
                y_plus
            };
            assert!(
                (u_plus - law).abs() < 1e-9 * law,
                "{u_t} {y}: {u_plus} {law}"
            );
        }
        let yl = y_plus_laminar();
        let at = |f: f64| friction_velocity(yl * yl * nu / 0.01 * f, 0.01, nu) / f.sqrt();
        assert!((at(1.0 - 1e-9) - at(1.0 + 1e-9)).abs() < 1e-6 * at(1.0));
    }

    #[test]
    fn pair_without_the_law_is_morris_and_with_it_splits_slip_normal_and_jump() {
        let du = Vector::<2>::new(3.0, -1.0);
        let weight = |nu: f64| 2.0 * nu;
        let n = Vector::<2>::new(0.0, 1.0);
        assert_eq!(wall_pair(&du, &n, 0.5, None, weight), du);
        let shear = WallShear {
            jump: vec![Vector::<2>::new(-2.0, 0.0)],
            nu: vec![4.0],
            u_tau: vec![0.0],
            nu_fluid: 0.125,
            nu_sps: vec![0.125],
        };
        // S = (1, −1): normal (0, −1)·2·0.5, tangential (1, 0)·2·0.25, jump −(−2, 0)·2·4.
        assert_eq!(
            wall_pair(&du, &n, 0.5, Some((&shear, 0, 0)), weight),
            Vector::<2>::new(16.5, -1.0)
        );
    }
}
