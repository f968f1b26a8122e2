//! Solids to wall particles on the case lattice (paper §3.1): inside a solid, within one
//! kernel support of its surface (a shell; never filling fixed walls and force-coupled bodies
//! further), or everywhere inside for filled (PMS) bodies; each with its distance d, unit
//! normal n̂ into the fluid, side tag and virtual marker x_v = x_w + 2 d n̂.
//!
//! Points are classified in parallel and collected in lattice order, so the result does not
//! depend on the thread count.

pub mod advice;
pub mod alignment;
mod ghost;
mod lattice;
pub(crate) use ghost::bitangent;
pub use lattice::Lattice;

use crate::geometry::{Shape, Solids};
use crate::particles::{WallSet, NO_SIDE};
use crate::Vector;
use rayon::prelude::*;

/// Within this fraction of d₀ of a solid's face a lattice point counts as in the solid: a face
/// on the lattice (the real girder's deck end at d₀ = 0.2, its webs' faces at 0.1) would put
/// water on it, without the wall particle d₀/2 behind it that the kernel needs there.
const ON_SURFACE: f64 = 1e-9;

/// Whether a lattice point at signed distance s from the solids is a wall point (inside, or
/// on a face), not water.
pub fn in_solid(s: f64, d0: f64) -> bool {
    s < ON_SURFACE * d0
}

/// The distance d of a wall particle at signed distance s: −s, except on a face, where the
/// particle stands d₀/4 behind a face assumed d₀/4 in front of it. With d = 0 its marker
/// x_w + 2d n̂ would be the particle itself, on the face, half in the solid: exactly the wet
/// fraction at which a probe counts as dry (boundary::DRY_FRACTION), and round-off made two
/// of the real girder's flange particles at d₀ = 0.1 dry (p = 0) under 2 m of water.
fn wall_distance(s: f64, d0: f64) -> f64 {
    if s > -ON_SURFACE * d0 {
        0.25 * d0
    } else {
        -s
    }
}

/// Wall particles of the union of `solids` on the lattice points in [lo, hi].
pub fn walls<const D: usize>(
    solids: &Solids<D>,
    lattice: &Lattice<D>,
    lo: &Vector<D>,
    hi: &Vector<D>,
    support: f64,
) -> WallSet<D> {
    let mut walls = WallSet::<D>::default();
    if solids.shapes.is_empty() {
        return walls;
    }
    // Side tags only where a part is thinner than the support: elsewhere no fluid particle
    // reaches a wall particle through the solid, and dropping pairs by tag near convex
    // corners would cost force accuracy (a rotated box's pair force was 4 % off, issue 5).
    let sided: Vec<bool> = solids
        .shapes
        .iter()
        .map(|s| s.thinnest().is_some_and(|t| t < support))
        .collect();
    let kept: Vec<_> = lattice
        .points_in(lo, hi)
        .into_par_iter()
        .filter_map(|idx| {
            let x = lattice.point(&idx);
            let (s, n, k, side) = solids.distance_side(&x)?;
            let filled = solids.filled.get(k).copied().unwrap_or(false);
            let side = if sided[k] { side } else { NO_SIDE };
            (in_solid(s, lattice.d0) && (-s < support || filled)).then_some((
                x,
                n,
                wall_distance(s, lattice.d0),
                k as u16,
                side,
            ))
        })
        .collect();
    for (x, n, d, k, side) in kept {
        walls.push_with_side(x, n, d, k, side);
    }
    for (k, shape) in solids.shapes.iter().enumerate() {
        let filled = solids.filled.get(k).copied().unwrap_or(false);
        if sided[k] && !filled {
            push_ghosts(
                solids, shape, k as u16, lattice, lo, hi, support, &mut walls,
            );
        }
    }
    walls
}

/// The ghosts of a thin-walled shape (ghost.rs) on the lattice points in [lo, hi] clear of
/// every solid or in its own shell, in lattice order.
#[allow(clippy::too_many_arguments)]
fn push_ghosts<const D: usize>(
    solids: &Solids<D>,
    shape: &Shape<D>,
    solid: u16,
    lattice: &Lattice<D>,
    lo: &Vector<D>,
    hi: &Vector<D>,
    support: f64,
    walls: &mut WallSet<D>,
) {
    let Some((rlo, rhi)) = ghost::reach(shape, support) else {
        return;
    };
    let (lo, hi) = (lo.sup(&rlo), hi.inf(&rhi));
    let found: Vec<_> = lattice
        .points_in(&lo, &hi)
        .into_par_iter()
        .map(|idx| lattice.point(&idx))
        .filter_map(|x| {
            let (s, _, k) = solids.distance(&x)?;
            let ghosts = ghost::ghosts_of(shape, &x, support, lattice.d0);
            if !in_solid(s, lattice.d0) {
                return Some((x, ghosts));
            }
            // Inside this shape's shell, a particle serves the face nearest to it; a face
            // facing the other way (a thin plate's other side) gets a ghost there too.
            let (own, n) = shape.distance(&x);
            (k == solid as usize && -own < support).then(|| {
                let other = ghosts
                    .into_iter()
                    .filter(|g| g.normal.dot(&n) < 0.0)
                    .collect();
                (x, other)
            })
        })
        .collect();
    for (x, ghosts) in found {
        for g in ghosts {
            walls.push_with_side(x, g.normal, g.depth, solid, g.face);
            walls.set_ghost(walls.len() - 1, g.tangent, g.reach, g.far);
        }
    }
}

/// Lattice points in [lo, hi] inside one shape (the filled voxelisation).
pub fn filled<const D: usize>(
    shape: &Shape<D>,
    lattice: &Lattice<D>,
    lo: &Vector<D>,
    hi: &Vector<D>,
) -> Vec<Vector<D>> {
    lattice
        .points_in(lo, hi)
        .into_par_iter()
        .map(|idx| lattice.point(&idx))
        .filter(|x| shape.distance(x).0 < 0.0)
        .collect()
}
