//! Uniform cell grid over a set of source points: source indices counting-sorted by cell
//! (cell starts + sorted index array), and the cell ordering used for memory locality.

use super::Periodicity;
use crate::Vector;
use rayon::prelude::*;
use std::ops::Range;

/// Smallest relative enlargement of the cell side over the search radius. The enlargement
/// keeps a source within the radius inside the 3^D block of cells around its query despite
/// rounding in the cell-index arithmetic; it grows with the coordinate magnitude (see
/// [`CellGrid::new`]).
const MIN_MARGIN: f64 = 1e-9;

/// Cap on cells along one axis (larger extents get proportionally larger cells).
const MAX_CELLS_PER_AXIS: f64 = (1u64 << 40) as f64;

/// Dense cell arrays are used while `cells <= DENSE_FACTOR * sources + DENSE_SLACK`;
/// beyond that, occupied cells are kept as sorted keys searched by bisection.
const DENSE_FACTOR: u128 = 8;
const DENSE_SLACK: u128 = 1024;

/// Axis-aligned lattice of cells: origin, cell side and cell count per axis.
#[derive(Debug, Clone)]
struct Lattice<const D: usize> {
    origin: [f64; D],
    h: [f64; D],
    n: [u64; D],
    periodic: [bool; D],
}

/// Component-wise bounding box; `([0; D], [0; D])` for no points.
fn bounds<const D: usize>(points: &[Vector<D>]) -> ([f64; D], [f64; D]) {
    if points.is_empty() {
        return ([0.0; D], [0.0; D]);
    }
    let mut lo = [f64::INFINITY; D];
    let mut hi = [f64::NEG_INFINITY; D];
    for p in points {
        for k in 0..D {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (lo, hi)
}

impl<const D: usize> Lattice<D> {
    /// Cells of side at least `h`. Open axes cover the bounding box `lo..=hi`; a periodic
    /// axis is split into `floor(L/h)` (at least 1) equal cells of side `L/n >= h`.
    fn new(lo: &[f64; D], hi: &[f64; D], h: f64, periodic: &Periodicity<D>) -> Self {
        let mut l = Lattice {
            origin: [0.0; D],
            h: [h; D],
            n: [1; D],
            periodic: [false; D],
        };
        for k in 0..D {
            match periodic.axes[k] {
                Some((plo, phi)) => {
                    let len = phi - plo;
                    let n = (len / h).floor().clamp(1.0, MAX_CELLS_PER_AXIS);
                    l.origin[k] = plo;
                    l.h[k] = len / n;
                    l.n[k] = n as u64;
                    l.periodic[k] = true;
                }
                None => {
                    let ext = hi[k] - lo[k];
                    let side = h.max(ext / (MAX_CELLS_PER_AXIS - 1.0));
                    l.origin[k] = lo[k];
                    l.h[k] = side;
                    l.n[k] = (ext / side).floor().clamp(0.0, MAX_CELLS_PER_AXIS - 1.0) as u64 + 1;
                }
            }
        }
        l
    }

    /// Unclamped cell coordinate along axis `k` (as a float, possibly far out of range).
    #[inline]
    fn raw(&self, k: usize, x: f64) -> f64 {
        ((x - self.origin[k]) / self.h[k]).floor()
    }

    /// The cell containing a point: wrapped on periodic axes, clamped to the lattice on open
    /// axes (a non-finite coordinate lands in cell 0).
    #[inline]
    fn cell_of(&self, x: &Vector<D>) -> [u64; D] {
        let mut c = [0u64; D];
        for k in 0..D {
            let f = self.raw(k, x[k]);
            let top = (self.n[k] - 1) as f64;
            let f = if self.periodic[k] {
                f.rem_euclid(self.n[k] as f64)
            } else {
                f
            };
            c[k] = f.clamp(0.0, top) as u64;
        }
        c
    }

    /// Distinct cells along axis `k` that can hold a source within one cell side of the
    /// coordinate `x`, ascending. Empty when `x` is more than a cell outside an open axis.
    #[inline]
    fn axis_cells(&self, k: usize, x: f64) -> ([u64; 3], usize) {
        let n = self.n[k];
        if self.periodic[k] {
            if n <= 3 {
                return ([0, 1, 2], n as usize);
            }
            let c = (self.raw(k, x).rem_euclid(n as f64) as u64).min(n - 1);
            let cells = if c == 0 {
                [0, 1, n - 1]
            } else if c == n - 1 {
                [0, n - 2, n - 1]
            } else {
                [c - 1, c, c + 1]
            };
            (cells, 3)
        } else {
            let c = self.raw(k, x).clamp(-2.0, n as f64 + 1.0) as i64;
            let lo = (c - 1).max(0);
            let hi = (c + 1).min(n as i64 - 1);
            if lo > hi {
                return ([0; 3], 0);
            }
            let lo = lo as u64;
            ([lo, lo + 1, lo + 2], (hi - lo as i64 + 1) as usize)
        }
    }

    /// Number of cells, saturating.
    fn total(&self) -> u128 {
        self.n
            .iter()
            .fold(1u128, |t, &n| t.saturating_mul(u128::from(n)))
    }
}

/// Where the sources of each cell sit in the sorted arrays.
#[derive(Debug, Clone)]
enum Bins<const D: usize> {
    /// Every cell, row-major (last axis fastest): cell `c` holds `starts[c]..starts[c + 1]`.
    Dense {
        strides: [usize; D],
        starts: Vec<u32>,
    },
    /// Occupied cells only, keys ascending: `keys[j]` holds `starts[j]..starts[j + 1]`.
    Sparse {
        keys: Vec<[u64; D]>,
        starts: Vec<u32>,
    },
}

/// Source points binned in a uniform grid of cells no smaller than the search radius, for
/// fixed-radius queries (see [`CellGrid::neighbors_into`]).
#[derive(Debug, Clone)]
pub struct CellGrid<const D: usize> {
    lattice: Lattice<D>,
    periodicity: Periodicity<D>,
    radius: f64,
    /// Source indices sorted by cell, ascending within a cell.
    ids: Vec<u32>,
    /// Source positions in the order of `ids`.
    positions: Vec<Vector<D>>,
    bins: Bins<D>,
}

impl<const D: usize> CellGrid<D> {
    /// Bins `sources` for queries of radius `radius`. The cell side is the radius enlarged by
    /// `max(1e-9, 64·ε·(s/radius + 1))`, s the largest coordinate magnitude of the sources and
    /// periodic bounds; on a periodic axis of length L there are `floor(L/side)` cells (at
    /// least 1). Open axes span the bounding box of the sources.
    ///
    /// # Panics
    /// If `radius` is not finite and positive, a periodic axis has non-finite bounds or
    /// `lo >= hi`, or there are more than `u32::MAX` sources.
    pub fn new(sources: &[Vector<D>], radius: f64, periodic: &Periodicity<D>) -> Self {
        assert!(D >= 1, "dimension must be at least 1");
        assert!(
            radius.is_finite() && radius > 0.0,
            "search radius must be finite and positive, got {radius}"
        );
        assert!(
            sources.len() <= u32::MAX as usize,
            "at most u32::MAX sources are supported"
        );
        let (lo, hi) = bounds(sources);
        let mut scale = 0.0f64;
        for k in 0..D {
            scale = scale.max(lo[k].abs()).max(hi[k].abs());
            if let Some((plo, phi)) = periodic.axes[k] {
                assert!(
                    plo.is_finite() && phi.is_finite() && plo < phi,
                    "periodic axis {k} needs finite bounds lo < hi, got [{plo}, {phi})"
                );
                scale = scale.max(plo.abs()).max(phi.abs());
            }
        }
        let margin = MIN_MARGIN.max(64.0 * f64::EPSILON * (scale / radius + 1.0));
        let lattice = Lattice::new(&lo, &hi, radius * (1.0 + margin), periodic);
        let cells: Vec<[u64; D]> = sources.par_iter().map(|x| lattice.cell_of(x)).collect();

        let total = lattice.total();
        let m = sources.len();
        let (ids, bins) = if total <= DENSE_FACTOR * m as u128 + DENSE_SLACK {
            let total = total as usize;
            let mut strides = [1usize; D];
            for k in (0..D - 1).rev() {
                strides[k] = strides[k + 1] * lattice.n[k + 1] as usize;
            }
            let linear =
                |c: &[u64; D]| -> usize { (0..D).map(|k| c[k] as usize * strides[k]).sum() };
            let mut starts = vec![0u32; total + 1];
            for c in &cells {
                starts[linear(c) + 1] += 1;
            }
            for j in 0..total {
                starts[j + 1] += starts[j];
            }
            let mut next = starts.clone();
            let mut ids = vec![0u32; m];
            for (i, c) in cells.iter().enumerate() {
                let slot = &mut next[linear(c)];
                ids[*slot as usize] = i as u32;
                *slot += 1;
            }
            (ids, Bins::Dense { strides, starts })
        } else {
            let mut keyed: Vec<([u64; D], u32)> = cells.into_iter().zip(0..m as u32).collect();
            keyed.par_sort_unstable();
            let mut keys = Vec::new();
            let mut starts = Vec::new();
            for (j, (key, _)) in keyed.iter().enumerate() {
                if keys.last() != Some(key) {
                    keys.push(*key);
                    starts.push(j as u32);
                }
            }
            starts.push(m as u32);
            let ids = keyed.into_iter().map(|(_, i)| i).collect();
            (ids, Bins::Sparse { keys, starts })
        };
        let positions = ids.iter().map(|&i| sources[i as usize]).collect();
        CellGrid {
            lattice,
            periodicity: *periodic,
            radius,
            ids,
            positions,
            bins,
        }
    }

    /// The search radius the grid was built for.
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The periodicity the grid was built with.
    pub fn periodicity(&self) -> &Periodicity<D> {
        &self.periodicity
    }

    /// Number of sources.
    pub fn len(&self) -> usize {
        self.ids.len()
    }

    /// True when there are no sources.
    pub fn is_empty(&self) -> bool {
        self.ids.is_empty()
    }

    /// Cells along each axis.
    pub fn cells_per_axis(&self) -> [u64; D] {
        self.lattice.n
    }

    /// True when every cell has a slot in a dense array (rather than bisection over the
    /// occupied cells).
    pub fn is_dense(&self) -> bool {
        matches!(self.bins, Bins::Dense { .. })
    }

    /// Calls `f` with ranges of the sorted arrays covering every source in the cells around
    /// `q`: the 3^D block of cells (fewer where an open axis ends or a periodic axis has fewer
    /// than 3 cells), each cell at most once.
    #[inline]
    fn for_each_span(&self, q: &Vector<D>, mut f: impl FnMut(Range<usize>)) {
        let last = D - 1;
        let mut cells = [[0u64; 3]; D];
        let mut counts = [0usize; D];
        for k in 0..D {
            (cells[k], counts[k]) = self.lattice.axis_cells(k, q[k]);
            if counts[k] == 0 {
                return;
            }
        }
        // Consecutive cells along the last axis are adjacent in memory: merge them into runs.
        let mut runs = [(0u64, 0u64); 3];
        let mut nruns = 0;
        for &c in &cells[last][..counts[last]] {
            if nruns > 0 && runs[nruns - 1].1 + 1 == c {
                runs[nruns - 1].1 = c;
            } else {
                runs[nruns] = (c, c);
                nruns += 1;
            }
        }
        let runs = &runs[..nruns];
        let mut pick = [0usize; D];
        loop {
            match &self.bins {
                Bins::Dense { strides, starts } => {
                    let base: usize = (0..last)
                        .map(|k| cells[k][pick[k]] as usize * strides[k])
                        .sum();
                    for &(a, b) in runs {
                        f(starts[base + a as usize] as usize
                            ..starts[base + b as usize + 1] as usize);
                    }
                }
                Bins::Sparse { keys, starts } => {
                    let mut key = [0u64; D];
                    for k in 0..last {
                        key[k] = cells[k][pick[k]];
                    }
                    for &(a, b) in runs {
                        key[last] = a;
                        let first = keys.partition_point(|c| *c < key);
                        key[last] = b;
                        let end = keys.partition_point(|c| *c <= key);
                        if first < end {
                            f(starts[first] as usize..starts[end] as usize);
                        }
                    }
                }
            }
            let mut k = last;
            loop {
                if k == 0 {
                    return;
                }
                k -= 1;
                pick[k] += 1;
                if pick[k] < counts[k] {
                    break;
                }
                pick[k] = 0;
            }
        }
    }

    /// Appends to `out` the index of every source `s` with
    /// `|periodicity.displacement(q, s)| <= radius`, in cell order (not sorted). The test is
    /// `norm_squared() <= radius²`, exactly as in [`super::brute_force`].
    #[inline]
    pub fn neighbors_into(&self, q: &Vector<D>, out: &mut Vec<u32>) {
        let r2 = self.radius * self.radius;
        if self.periodicity.is_none() {
            self.for_each_span(q, |s| {
                for (p, &id) in self.positions[s.clone()].iter().zip(&self.ids[s]) {
                    if (q - p).norm_squared() <= r2 {
                        out.push(id);
                    }
                }
            });
        } else {
            self.for_each_span(q, |s| {
                for (p, &id) in self.positions[s.clone()].iter().zip(&self.ids[s]) {
                    if self.periodicity.displacement(q, p).norm_squared() <= r2 {
                        out.push(id);
                    }
                }
            });
        }
    }
}

/// A permutation of `0..points.len()` that sorts the points by the cell of side `cell`
/// containing them, cells taken over the points' bounding box in row-major order (axis 0
/// slowest, the last axis fastest), ties by original index. Gathering particle data in this
/// order keeps spatial neighbours close in memory.
///
/// # Panics
/// If `cell` is not finite and positive, or there are more than `u32::MAX` points.
pub fn cell_order<const D: usize>(points: &[Vector<D>], cell: f64) -> Vec<u32> {
    assert!(
        cell.is_finite() && cell > 0.0,
        "cell side must be finite and positive, got {cell}"
    );
    assert!(
        points.len() <= u32::MAX as usize,
        "at most u32::MAX points are supported"
    );
    let (lo, hi) = bounds(points);
    let lattice = Lattice::new(&lo, &hi, cell, &Periodicity::none());
    let mut keyed: Vec<([u64; D], u32)> = points
        .par_iter()
        .enumerate()
        .map(|(i, x)| (lattice.cell_of(x), i as u32))
        .collect();
    keyed.par_sort_unstable();
    keyed.into_iter().map(|(_, i)| i).collect()
}
