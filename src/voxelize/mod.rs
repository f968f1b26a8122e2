//! Solids to wall particles on the case lattice (paper §3.1): inside a solid, within one
//! kernel support of its surface (a shell; never filling fixed walls and force-coupled bodies
//! further), or everywhere inside for filled (PMS) bodies; each with its distance d, unit
//! normal n̂ into the fluid, side tag and virtual marker x_v = x_w + 2 d n̂.
//!
//! Points are classified in parallel and collected in lattice order, so the result does not
//! depend on the thread count.

pub mod advice;
pub mod alignment;
mod lattice;
pub use lattice::Lattice;

use crate::geometry::{Shape, Solids};
use crate::particles::{WallSet, NO_SIDE};
use crate::Vector;
use rayon::prelude::*;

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
            (s < 0.0 && (-s < support || filled)).then_some((x, n, -s, k as u16, side))
        })
        .collect();
    for (x, n, d, k, side) in kept {
        walls.push_with_side(x, n, d, k, side);
    }
    walls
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
