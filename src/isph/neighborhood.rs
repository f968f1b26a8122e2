//! The neighbour lists one phase of a step needs: fluid particles and the wall probes (markers
//! for virtual-marker walls, the wall particles themselves for dummy walls) against the union
//! of fluid and wall particles. Index j < n_fluid is fluid j, j ≥ n_fluid is wall j − n_fluid.
//!
//! Side-tagged (mesh) walls are filtered by the side rule (side_rule.rs).

use super::side_rule::SideRule;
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
        let n = fluid_pos.len();
        let fl = neighbors::build(fluid_pos, &all_pos, par.radius, &par.periodic);
        let probes = match par.boundary {
            BoundaryKind::VirtualMarker => &walls.marker,
            BoundaryKind::Dummy => &walls.pos,
        };
        let wl = neighbors::build(probes, &all_pos, par.radius, &par.periodic);
        let (fl, wl) = match SideRule::new(par, walls) {
            Some(rule) => {
                let j_wall = |j: u32| (j as usize).checked_sub(n);
                let fl = fl.retain(|f, j| j_wall(j).is_none_or(|w| rule.reads(&fluid_pos[f], w)));
                let faces = rule.occluding_faces(&fl, n);
                let hidden = |a: usize, b: usize| rule.hidden_behind(&faces[a], &fluid_pos[b]);
                let markers = par.boundary == BoundaryKind::VirtualMarker;
                (
                    fl.retain(|f, j| {
                        let j = j as usize;
                        j >= n || !(hidden(f, j) || hidden(j, f))
                    }),
                    // A dummy probe is the wall particle itself: its walls are not filtered.
                    wl.retain(|w, j| match j_wall(j) {
                        None => rule.sees(&fluid_pos[j as usize], w),
                        Some(k) => !markers || rule.reads(&walls.marker[w], k),
                    }),
                )
            }
            None => (fl, wl),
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
