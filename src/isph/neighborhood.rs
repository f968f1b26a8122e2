//! The neighbour lists one phase of a step needs: fluid particles and the wall probes (markers
//! for virtual-marker walls, the wall particles themselves for dummy walls) against the union
//! of fluid and wall particles. Index j < n_fluid is fluid j, j ≥ n_fluid is wall j − n_fluid.
//!
//! Side rule for side-tagged (mesh) walls, so that across a plate thinner than the kernel
//! support fluid on one side never reads the other side (DESIGN §2): a fluid particle f pairs
//! with wall particle w only when it lies on w's side, (x_f − x_w)·n̂_w > 0, and w's marker
//! reads fluid only on that side too. Walls of analytic solids are not filtered.

use super::Params;
use crate::config::model::BoundaryKind;
use crate::neighbors::{self, NeighborList};
use crate::particles::{FluidSet, WallSet, NO_SIDE};
use crate::Vector;

pub struct Neighborhood<const D: usize> {
    pub n_fluid: usize,
    /// Fluid positions followed by wall positions.
    pub all_pos: Vec<Vector<D>>,
    pub fluid: NeighborList,
    /// Neighbours of each wall particle's probe point.
    pub walls: NeighborList,
}

impl<const D: usize> Neighborhood<D> {
    pub fn build(par: &Params<D>, fluid_pos: &[Vector<D>], walls: &WallSet<D>) -> Self {
        let mut all_pos = Vec::with_capacity(fluid_pos.len() + walls.len());
        all_pos.extend_from_slice(fluid_pos);
        all_pos.extend_from_slice(&walls.pos);
        let n = fluid_pos.len();
        let fl = neighbors::build(fluid_pos, &all_pos, par.radius, &par.periodic);
        let probes = match par.boundary {
            BoundaryKind::VirtualMarker => &walls.marker,
            BoundaryKind::Dummy => &walls.pos,
        };
        let wl = neighbors::build(probes, &all_pos, par.radius, &par.periodic);
        let (fl, wl) = if walls.side.iter().any(|&s| s != NO_SIDE) {
            let facing = |f: usize, w: usize| {
                walls.side[w] == NO_SIDE
                    || par
                        .periodic
                        .displacement(&fluid_pos[f], &walls.pos[w])
                        .dot(&walls.normal[w])
                        > 0.0
            };
            let j_wall = |j: u32| (j as usize).checked_sub(n);
            (
                fl.retain(|f, j| j_wall(j).is_none_or(|w| facing(f, w))),
                wl.retain(|w, j| j_wall(j).is_some() || facing(j as usize, w)),
            )
        } else {
            (fl, wl)
        };
        Neighborhood {
            n_fluid: fluid_pos.len(),
            all_pos,
            fluid: fl,
            walls: wl,
        }
    }

    pub fn for_fluid(par: &Params<D>, fluid: &FluidSet<D>, walls: &WallSet<D>) -> Self {
        Self::build(par, &fluid.pos, walls)
    }

    pub fn is_wall(&self, j: usize) -> bool {
        j >= self.n_fluid
    }
}
