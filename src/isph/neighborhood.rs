//! The neighbour lists one phase of a step needs: fluid particles and the wall probes (markers
//! for virtual-marker walls, the wall particles themselves for dummy walls) against the union
//! of fluid and wall particles. Index j < n_fluid is fluid j, j ≥ n_fluid is wall j − n_fluid.
//!
//! Side-tagged (mesh) walls are filtered by the side rule (side_rule.rs).

use super::side_rule::SideRule;
use super::Params;
use crate::config::model::BoundaryKind;
use crate::neighbors::{self, NeighborList};
use crate::particles::{FluidSet, WallSet, WATER};
use crate::Vector;

pub struct Neighborhood<const D: usize> {
    pub n_fluid: usize,
    /// Fluid positions followed by wall positions.
    pub all_pos: Vec<Vector<D>>,
    pub fluid: NeighborList,
    /// Neighbours of each wall particle's probe point.
    pub walls: NeighborList,
    /// The material density of each fluid particle (ρ₀, or a PMS body's ρ_s); empty when
    /// every particle is water.
    pub density: Vec<f64>,
    /// Whether each fluid particle belongs to a PMS body; empty when none does.
    pub in_body: Vec<bool>,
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
            density: Vec::new(),
            in_body: Vec::new(),
        }
    }

    pub fn for_fluid(par: &Params<D>, fluid: &FluidSet<D>, walls: &WallSet<D>) -> Self {
        let mut nb = Self::build(par, &fluid.pos, walls);
        // A case without PMS bodies has none of their particles: no scan of the set.
        if !par.pms_density.is_empty() {
            nb.density = fluid
                .body
                .iter()
                .map(|&b| match b {
                    WATER => par.rho0,
                    b => par.pms_density[b as usize],
                })
                .collect();
            nb.in_body = fluid.body.iter().map(|&b| b != WATER).collect();
        }
        nb
    }

    /// Whether fluid particle i belongs to a PMS body.
    pub fn is_body(&self, i: usize) -> bool {
        self.in_body.get(i).copied().unwrap_or(false)
    }

    /// The material density of particle j (fluid or wall: walls are read as water).
    pub fn rho(&self, par: &Params<D>, j: usize) -> f64 {
        self.density.get(j).copied().unwrap_or(par.rho0)
    }

    /// ρ₀ · 2/(ρ_i + ρ_j): the factor of the variable-density PPE ρ₀∇·(∇p/ρ) on pair i, j
    /// over the constant-density one (1 between water particles).
    pub fn pair_factor(&self, par: &Params<D>, i: usize, j: usize) -> f64 {
        if self.density.is_empty() {
            return 1.0;
        }
        2.0 * par.rho0 / (self.rho(par, i) + self.rho(par, j))
    }

    pub fn is_wall(&self, j: usize) -> bool {
        j >= self.n_fluid
    }
}
