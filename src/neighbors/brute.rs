//! The O(N·M) reference search, the oracle for the cell grid.

use super::{NeighborList, Periodicity};
use crate::Vector;

/// Every source `s` with `periodic.displacement(q, s).norm_squared() <= radius²`, for each
/// query `q` in turn, by testing all pairs. Same output as [`super::build`].
pub fn brute_force<const D: usize>(
    queries: &[Vector<D>],
    sources: &[Vector<D>],
    radius: f64,
    periodic: &Periodicity<D>,
) -> NeighborList {
    let r2 = radius * radius;
    let mut offsets = Vec::with_capacity(queries.len() + 1);
    let mut indices = Vec::new();
    offsets.push(0);
    for q in queries {
        for (j, s) in sources.iter().enumerate() {
            if periodic.displacement(q, s).norm_squared() <= r2 {
                indices.push(j as u32);
            }
        }
        offsets.push(indices.len());
    }
    NeighborList { offsets, indices }
}
