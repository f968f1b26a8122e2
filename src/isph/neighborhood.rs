//! The neighbour lists one phase of a step needs: fluid particles and the wall probes (markers
//! for virtual-marker walls, the wall particles themselves for dummy walls) against the union
//! of fluid and wall particles. Index j < n_fluid is fluid j, j ≥ n_fluid is wall j − n_fluid.

use super::Params;
use crate::config::model::BoundaryKind;
use crate::neighbors::{self, NeighborList};
use crate::particles::{FluidSet, WallSet};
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
        let fl = neighbors::build(fluid_pos, &all_pos, par.radius, &par.periodic);
        let probes = match par.boundary {
            BoundaryKind::VirtualMarker => &walls.marker,
            BoundaryKind::Dummy => &walls.pos,
        };
        let wl = neighbors::build(probes, &all_pos, par.radius, &par.periodic);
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
