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

/// A fluid particle behind the face of a wall particle it lies over (0 ≤ r·n̂ < d, and
/// within the lateral radius [`lateral_radius`] of its normal line) has crossed the solid's
/// surface between wall particles: it is put back d₀/2 in front of that face and loses its
/// normal velocity into it, relative to the wall's. Two ways in, both measured:
/// - a moving body's face sweeping through the fluid lattice (the floating box, whose bottom
///   let particles into its shell);
/// - in 3D, the open centre of each square of four wall particles: it lies d₀/√2 from all
///   four, beyond the isotropic contact's d₀/2, and the cells of every layer line up, so a
///   surge's one-layer tip fell straight through the floor (Yeh & Petroff's bore at
///   d₀ = 0.02 and the 3D surge at d₀ = 0.5, VALIDATION.md).
///
/// Water beyond the wall particle (r·n̂ < 0) is on the solid's far side, not in it: with
/// r·n̂ < d alone the girder's deck particles facing down threw the water resting on the deck
/// through it, 0.27 m at d₀ = 0.05, and the girder at rest in still water blew up at its
/// third step.
fn behind_face<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    walls: &WallSet<D>,
    i: usize,
    x: &mut Vector<D>,
    u: &mut Vector<D>,
) -> bool {
    let half = 0.5 * par.d0;
    let Some((w, rn)) = faces_over(par, nb, walls, i, x).find(|&(w, rn)| rn < walls.dist[w]) else {
        return false;
    };
    let n = walls.normal[w];
    *x += n * (walls.dist[w] + half - rn);
    let un = (*u - walls.wall_vel[w]).dot(&n);
    if un < 0.0 {
        *u -= n * un;
    }
    true
}

/// The wall faces fluid particle `i` at `x` lies over: its wall neighbours w in front of whose
/// centre it is (r·n̂ ≥ 0) within the face's lateral radius, with r·n̂.
fn faces_over<'a, const D: usize>(
    par: &'a Params<D>,
    nb: &'a Neighborhood<D>,
    walls: &'a WallSet<D>,
    i: usize,
    x: &'a Vector<D>,
) -> impl Iterator<Item = (usize, f64)> + 'a {
    let nf = nb.n_fluid;
    let lateral = lateral_radius::<D>(par.d0);
    nb.fluid.of(i).iter().filter_map(move |&j| {
        let j = j as usize;
        if !nb.is_wall(j) {
            return None;
        }
        let w = j - nf;
        let n = walls.normal[w];
        let r = par.periodic.displacement(x, &walls.pos[w]);
        let rn = r.dot(&n);
        (rn >= 0.0 && (r - n * rn).norm() < lateral).then_some((w, rn))
    })
}

/// The narrowest gap between two facing solid surfaces, in units of d₀, that a fluid particle
/// is kept in. A particle needs d₀ (d₀/2 to each face, [`CONTACT_DISTANCE`]); in a narrower gap
/// the two contacts contradict each other and the last one applied wins, pushing it into the
/// other solid. The margin below 1 keeps a lattice row in a gap of exactly d₀ (a one-row
/// channel) whatever the round-off.
pub const SQUEEZE_GAP: f64 = 0.9;

/// Whether the particle at `x` lies between two facing surfaces (normals more than 120° apart)
/// closer than [`SQUEEZE_GAP`] d₀ that are closing on each other: the film under a body
/// settling on the floor, which drains in a real flow and which the lattice cannot resolve
/// below one particle. The sinking box at d₀ = 0.02 hovered 0.65 d₀ over the floor on four
/// such particles (ρ ≈ 1150–1216) until one was pushed through the floor (VALIDATION.md,
/// moving bodies). A gap that is not closing keeps its water, however narrow: a fixed slot, or
/// a girder's end beside a channel wall, is geometry the lattice under-resolves, not a film
/// being squeezed out.
fn squeezed<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    walls: &WallSet<D>,
    i: usize,
    x: &Vector<D>,
) -> bool {
    let faces: Vec<(Vector<D>, f64, Vector<D>)> = faces_over(par, nb, walls, i, x)
        .map(|(w, rn)| (walls.normal[w], rn - walls.dist[w], walls.wall_vel[w]))
        .collect();
    faces.iter().enumerate().any(|(k, (na, ca, ua))| {
        faces[k + 1..].iter().any(|(n_b, cb, ub)| {
            let closing = (ub - ua).dot(na) < 0.0;
            na.dot(n_b) < -0.5 && ca + cb < SQUEEZE_GAP * par.d0 && closing
        })
    })
}

/// The radius about a wall particle's normal line that its face covers: the circumradius
/// of its lattice cell on the face, d₀/2 in 2D, d₀/√2 in 3D (the square centre that the
/// radius d₀/2 left open is the 3D leak).
fn lateral_radius<const D: usize>(d0: f64) -> f64 {
    0.5 * d0 * ((D - 1) as f64).sqrt()
}

/// The closest distance between a fluid and a wall particle allowed, in units of d₀.
pub const CONTACT_DISTANCE: f64 = 0.5;

/// What the contact did in a step.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Contacts {
    /// Particles it put back (solver.csv `wall_contacts`, the penetration count).
    pub moved: usize,
    /// Particles left in a gap narrower than [`SQUEEZE_GAP`] d₀, in the fluid set's order.
    pub squeezed: Vec<u32>,
}

/// Applies the contact to the new positions and velocities.
pub fn apply<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    walls: &WallSet<D>,
    pos: &mut [Vector<D>],
    vel: &mut [Vector<D>],
) -> Contacts {
    let nf = nb.n_fluid;
    let r_min = CONTACT_DISTANCE * par.d0;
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
            moved |= behind_face(par, nb, walls, i, x, u);
            (usize::from(moved), squeezed(par, nb, walls, i, x))
        })
        .collect::<Vec<_>>()
        .into_iter()
        .enumerate()
        .fold(Contacts::default(), |mut c, (i, (moved, squeezed))| {
            c.moved += moved;
            if squeezed {
                c.squeezed.push(i as u32);
            }
            c
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::particles::FluidSet;
    use std::path::Path;

    /// A particle that a step has carried 0.3 d₀ below a 3D floor's face at the centre of a
    /// square of four wall particles, moving down at 3 m/s. The isotropic contact alone
    /// cannot see it (the four are 0.73 d₀ away, beyond d₀/2): the leak of Yeh & Petroff's
    /// bore and the 3D surge. The behind-face check puts it d₀/2 in front of the face and
    /// takes its velocity into the floor.
    #[test]
    fn a_particle_below_the_open_centre_of_a_3d_floor_square_is_put_back_in_front_of_it() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let case = crate::config::load_case(&root.join("cases/hydrostatic_3d.yaml"), &[]).unwrap();
        let par = Params::<3>::from_case(&case);
        let (_, walls, _) = crate::scenario::build::<3>(&case, par.radius).unwrap();
        let d0 = par.d0;
        // Wall particles stand at (i + ½) d₀ over the floor (z = 0): a square's centre at 4 d₀.
        let (x, y) = (4.0 * d0, 4.0 * d0);
        let mut fluid = FluidSet::<3>::default();
        fluid.push(
            Vector::<3>::new(x, y, 0.5 * d0),
            Vector::<3>::zeros(),
            1000.0,
        );
        let nb = Neighborhood::for_fluid(&par, &fluid, &walls);
        let nearest = (0..walls.len())
            .map(|w| (walls.pos[w] - Vector::<3>::new(x, y, -0.3 * d0)).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(nearest > CONTACT_DISTANCE * d0, "{nearest}");
        let mut pos = vec![Vector::<3>::new(x, y, -0.3 * d0)];
        let mut vel = vec![Vector::<3>::new(0.5, 0.0, -3.0)];
        assert_eq!(apply(&par, &nb, &walls, &mut pos, &mut vel).moved, 1);
        assert!(
            (pos[0] - Vector::<3>::new(x, y, 0.5 * d0)).norm() < 1e-12 * d0,
            "{}",
            pos[0]
        );
        assert_eq!(vel[0], Vector::<3>::new(0.5, 0.0, 0.0));
    }

    /// A water particle centred between a floor and a lid `gap` d₀ apart (one row of wall
    /// particles each, d₀/2 behind its face), the lid moving down at `lid_speed`: whether the
    /// contact reports it squeezed.
    fn squeezed_between_plates(gap: f64, lid_speed: f64) -> Vec<u32> {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let case = crate::config::load_case(&root.join("cases/hydrostatic_2d.yaml"), &[]).unwrap();
        let par = Params::<2>::from_case(&case);
        let d0 = par.d0;
        let mut walls = WallSet::<2>::default();
        for k in -6..=6 {
            let x = k as f64 * d0;
            walls.push(
                Vector::<2>::new(x, -0.5 * d0),
                Vector::<2>::y(),
                0.5 * d0,
                0,
            );
            let lid = (gap + 0.5) * d0;
            walls.push(Vector::<2>::new(x, lid), -Vector::<2>::y(), 0.5 * d0, 1);
            *walls.wall_vel.last_mut().unwrap() = Vector::<2>::new(0.0, -lid_speed);
        }
        let mut fluid = FluidSet::<2>::default();
        let x = Vector::<2>::new(0.3 * d0, 0.5 * gap * d0);
        fluid.push(x, Vector::<2>::zeros(), 1000.0);
        let nb = Neighborhood::for_fluid(&par, &fluid, &walls);
        let (mut pos, mut vel) = (vec![x], vec![Vector::<2>::zeros()]);
        apply(&par, &nb, &walls, &mut pos, &mut vel).squeezed
    }

    /// A closing gap of one lattice row (d₀, a row of water between two walls) keeps its
    /// particle; below [`SQUEEZE_GAP`] d₀ the particle has no room and is reported. A gap that
    /// is not closing (fixed, or opening) keeps it at any width.
    #[test]
    fn a_particle_is_squeezed_only_in_a_closing_gap_narrower_than_a_lattice_row() {
        assert!(squeezed_between_plates(1.0, 0.1).is_empty());
        assert!(squeezed_between_plates(0.95, 0.1).is_empty());
        assert_eq!(squeezed_between_plates(0.85, 0.1), vec![0]);
        assert_eq!(squeezed_between_plates(0.3, 0.1), vec![0]);
        assert!(squeezed_between_plates(0.3, 0.0).is_empty());
        assert!(squeezed_between_plates(0.3, -0.1).is_empty());
    }
}
