//! The side rule for side-tagged (mesh) walls, so that across a plate thinner than the kernel
//! support water on one side never reads the other side (DESIGN §2), and sees a whole solid
//! behind its own face (the ghosts of voxelize::ghost fill the plate's far side for it).
//!
//! - Each lattice site of a side-tagged solid holds a shell particle, ghosts, or both. Water
//!   at x reads one particle per site: the first it can see (`WallSet::visible_from`: a shell
//!   particle from in front of it, a ghost from in front of its face within the face's
//!   extent); at a site inside the solid where it can see none (a one-particle deck's end
//!   from the side, the corner where a web meets the deck, the far rows of a part thicker
//!   than the support) the shell particle, whose kernel mass the water needs there; at a
//!   ghost-only site (in the other side's water) none.
//! - Fluid–fluid pairs behind a face whose ghosts one of the two sees, within the face's
//!   extent, are across the plate, and dropped both ways (`WallSet::hides`).
//! - A marker stands in its wall's water and reads walls as water there would.

use super::Params;
use crate::neighbors::NeighborList;
use crate::particles::{WallSet, NO_SIDE};
use crate::Vector;
use rayon::prelude::*;
use std::collections::HashMap;

pub(super) struct SideRule<'a, const D: usize> {
    par: &'a Params<D>,
    walls: &'a WallSet<D>,
    /// The side-tagged particles at each site, in index order (a shell particle first).
    sites: Vec<Vec<usize>>,
    /// The site of each wall particle (usize::MAX for walls of analytic solids).
    site_of: Vec<usize>,
}

impl<'a, const D: usize> SideRule<'a, D> {
    /// None when no wall is side-tagged.
    pub(super) fn new(par: &'a Params<D>, walls: &'a WallSet<D>) -> Option<Self> {
        if walls.side.iter().all(|&s| s == NO_SIDE) {
            return None;
        }
        let mut index: HashMap<[u64; D], usize> = HashMap::new();
        let mut sites: Vec<Vec<usize>> = Vec::new();
        let mut site_of = vec![usize::MAX; walls.len()];
        for w in (0..walls.len()).filter(|&w| walls.side[w] != NO_SIDE) {
            let key = walls.pos[w].map(f64::to_bits).into();
            let s = *index.entry(key).or_insert_with(|| {
                sites.push(Vec::new());
                sites.len() - 1
            });
            sites[s].push(w);
            site_of[w] = s;
        }
        Some(SideRule {
            par,
            walls,
            sites,
            site_of,
        })
    }

    /// Whether water at x can see wall particle w (`WallSet::visible_from`).
    pub(super) fn sees(&self, x: &Vector<D>, w: usize) -> bool {
        let r = self.par.periodic.displacement(x, &self.walls.pos[w]);
        self.walls.visible_from(w, &r)
    }

    /// Whether water at x reads wall particle w.
    pub(super) fn reads(&self, x: &Vector<D>, w: usize) -> bool {
        let Some(site) = self.sites.get(self.site_of[w]) else {
            return true;
        };
        let pick = site
            .iter()
            .find(|&&k| self.sees(x, k))
            .or_else(|| site.iter().find(|&&k| !self.walls.ghost[k]));
        pick == Some(&w)
    }

    /// For each fluid particle (lists `fl` over n fluid particles, already filtered by
    /// [`SideRule::reads`]), one ghost of each flat face whose ghosts it reads: the faces
    /// whose far side its kernel reaches through the plate.
    pub(super) fn occluding_faces(&self, fl: &NeighborList, n: usize) -> Vec<Vec<usize>> {
        let walls = self.walls;
        (0..n)
            .into_par_iter()
            .map(|f| {
                let mut faces: Vec<usize> = Vec::new();
                for &j in fl.of(f) {
                    let Some(w) = (j as usize).checked_sub(n) else {
                        continue;
                    };
                    if walls.ghost[w] && !faces.iter().any(|&g| walls.same_face(g, w)) {
                        faces.push(w);
                    }
                }
                faces
            })
            .collect()
    }

    /// Whether the water at y lies behind one of `faces` (from [`SideRule::occluding_faces`]).
    pub(super) fn hidden_behind(&self, faces: &[usize], y: &Vector<D>) -> bool {
        faces.iter().any(|&w| {
            let r = self.par.periodic.displacement(y, &self.walls.pos[w]);
            self.walls.hides(w, &r)
        })
    }
}
