//! Compressed neighbour lists (CSR) and their parallel construction from a cell grid.

use super::{CellGrid, Periodicity};
use crate::Vector;
use rayon::prelude::*;

/// Queries handled by one parallel task; each task fills one reusable buffer.
const QUERY_CHUNK: usize = 256;

/// Neighbours of each query in compressed-row form: the neighbours of query `i` are
/// `indices[offsets[i]..offsets[i + 1]]`, ascending source indices.
/// `offsets.len()` is the number of queries plus one.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NeighborList {
    pub offsets: Vec<usize>,
    pub indices: Vec<u32>,
}

impl NeighborList {
    /// A list of `n` queries with no neighbours.
    pub fn empty(n: usize) -> Self {
        NeighborList {
            offsets: vec![0; n + 1],
            indices: Vec::new(),
        }
    }

    /// Neighbours of query `i`, ascending.
    pub fn of(&self, i: usize) -> &[u32] {
        &self.indices[self.offsets[i]..self.offsets[i + 1]]
    }

    /// Number of queries.
    pub fn len(&self) -> usize {
        self.offsets.len().saturating_sub(1)
    }

    /// True when there are no queries.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Number of (query, source) pairs over all queries.
    pub fn total_pairs(&self) -> usize {
        self.indices.len()
    }

    /// The list without the pairs (query i, source j) for which `keep(i, j)` is false.
    pub fn retain(&self, keep: impl Fn(usize, u32) -> bool) -> NeighborList {
        let mut out = NeighborList {
            offsets: Vec::with_capacity(self.offsets.len()),
            indices: Vec::with_capacity(self.indices.len()),
        };
        out.offsets.push(0);
        for i in 0..self.len() {
            out.indices
                .extend(self.of(i).iter().copied().filter(|&j| keep(i, j)));
            out.offsets.push(out.indices.len());
        }
        out
    }
}

/// For every query, every source `s` with `|periodic.displacement(q, s)| <= radius`
/// (inclusive; coincident points included), via a [`CellGrid`] over the sources.
/// Deterministic: the result does not depend on the thread count.
///
/// # Panics
/// As [`CellGrid::new`].
pub fn build<const D: usize>(
    queries: &[Vector<D>],
    sources: &[Vector<D>],
    radius: f64,
    periodic: &Periodicity<D>,
) -> NeighborList {
    build_with_grid(&CellGrid::new(sources, radius, periodic), queries)
}

/// [`build`] against an existing grid, so that one grid serves several query sets.
pub fn build_with_grid<const D: usize>(grid: &CellGrid<D>, queries: &[Vector<D>]) -> NeighborList {
    if grid.is_empty() {
        return NeighborList::empty(queries.len());
    }
    // Each chunk: neighbour counts per query and the concatenated sorted rows.
    let chunks: Vec<(Vec<u32>, Vec<u32>)> = queries
        .par_chunks(QUERY_CHUNK)
        .map(|chunk| {
            let mut counts = Vec::with_capacity(chunk.len());
            let mut rows = Vec::new();
            for q in chunk {
                let start = rows.len();
                grid.neighbors_into(q, &mut rows);
                rows[start..].sort_unstable();
                counts.push((rows.len() - start) as u32);
            }
            (counts, rows)
        })
        .collect();

    let mut offsets = Vec::with_capacity(queries.len() + 1);
    offsets.push(0usize);
    let mut total = 0usize;
    for (counts, _) in &chunks {
        for &c in counts {
            total += c as usize;
            offsets.push(total);
        }
    }
    let mut indices = vec![0u32; total];
    let mut dests = Vec::with_capacity(chunks.len());
    let mut rest = indices.as_mut_slice();
    for (_, rows) in &chunks {
        let (head, tail) = rest.split_at_mut(rows.len());
        dests.push(head);
        rest = tail;
    }
    dests
        .into_par_iter()
        .zip(chunks.par_iter())
        .for_each(|(dst, (_, rows))| dst.copy_from_slice(rows));
    NeighborList { offsets, indices }
}
