//! Wall contact at the position update, the collision model of MPS (Koshizuka & Oka 1996;
//! Lee et al. 2011, J. Comput. Phys. 230) between fluid and wall particles: a fluid particle
//! that would come closer than d₀/2 to a wall particle is put back at d₀/2 from it along the
//! line of centres and loses its velocity towards it (inelastic), relative to the wall's own
//! velocity. The PPE keeps water off walls only where it has pressure: a free-surface
//! particle has p = 0, and the one- or two-particle-thick tip of a surge on a dry bed has no
//! pressure at all, so nothing stopped it sinking through the floor (ARCHITECTURE departure
//! 14). Fluid and wall particles share one lattice, so at rest no fluid particle is closer
//! than d₀ to a wall particle and this never acts; a particle sliding along a floor meets it
//! only when it reaches the wall face above a wall particle. Being isotropic, it needs no
//! normal, so the convex corners of boxes (where a wall particle's normal is one face's) are
//! handled like faces; a thin plate's far side is already out of the neighbour lists.

use super::{Neighborhood, Params};
use crate::particles::WallSet;
use crate::Vector;
use rayon::prelude::*;

/// A fluid particle behind the face of a moving wall particle it lies over (within d₀/2 of
/// its normal line, between it and the surface, 0 ≤ r·n̂ < d) has crossed the solid's
/// surface between two wall particles (a moving body's face sweeping through the fluid
/// lattice pushed it there; measured on the floating box, whose bottom let particles into its
/// shell): it is put back d₀/2 in front of that face and loses its normal velocity into it,
/// relative to the wall's. Fixed walls (and bodies at rest) are left to the isotropic contact
/// alone, so their results are unchanged. Water beyond the wall particle (r·n̂ < 0) is on the
/// solid's far side, not in it: with r·n̂ < d alone the girder's deck particles facing down
/// threw the water resting on the deck through it, 0.27 m at d₀ = 0.05, and the girder at rest
/// in still water blew up at its third step.
fn behind_face<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    walls: &WallSet<D>,
    i: usize,
    x: &mut Vector<D>,
    u: &mut Vector<D>,
) -> bool {
    let nf = nb.n_fluid;
    let half = 0.5 * par.d0;
    for &j in nb.fluid.of(i) {
        let j = j as usize;
        if !nb.is_wall(j) {
            continue;
        }
        let w = j - nf;
        if walls.wall_vel[w] == Vector::<D>::zeros() {
            continue;
        }
        let n = walls.normal[w];
        let r = par.periodic.displacement(x, &walls.pos[w]);
        let rn = r.dot(&n);
        if (0.0..walls.dist[w]).contains(&rn) && (r - n * rn).norm() < half {
            *x += n * (walls.dist[w] + half - rn);
            let un = (*u - walls.wall_vel[w]).dot(&n);
            if un < 0.0 {
                *u -= n * un;
            }
            return true;
        }
    }
    false
}

/// The closest distance between a fluid and a wall particle allowed, in units of d₀.
pub const CONTACT_DISTANCE: f64 = 0.5;

/// Applies the contact to the new positions and velocities; returns how many particles it
/// moved (solver.csv `wall_contacts`, the penetration count).
pub fn apply<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    walls: &WallSet<D>,
    pos: &mut [Vector<D>],
    vel: &mut [Vector<D>],
) -> usize {
    let nf = nb.n_fluid;
    let r_min = CONTACT_DISTANCE * par.d0;
    // Only moving walls need the face check; a scene of fixed walls skips its neighbour pass.
    let moving = walls.wall_vel.iter().any(|v| *v != Vector::<D>::zeros());
    pos.par_iter_mut()
        .zip(vel.par_iter_mut())
        .enumerate()
        .map(|(i, (x, u))| {
            let mut moved = false;
            for &j in nb.fluid.of(i) {
                let j = j as usize;
                if !nb.is_wall(j) {
                    continue;
                }
                let w = j - nf;
                let r = par.periodic.displacement(x, &walls.pos[w]);
                let dist = r.norm();
                if dist >= r_min || dist == 0.0 {
                    continue;
                }
                let e = r / dist;
                *x += e * (r_min - dist);
                let un = (*u - walls.wall_vel[w]).dot(&e);
                if un < 0.0 {
                    *u -= e * un;
                }
                moved = true;
            }
            if moving {
                moved |= behind_face(par, nb, walls, i, x, u);
            }
            usize::from(moved)
        })
        .sum()
}
