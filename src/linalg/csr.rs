//! Compressed sparse row matrix for the pressure Poisson system, stored in faer's
//! [`SparseRowMat`] so that faer's sparse direct solvers and operators apply to it unchanged.
//!
//! Rows are assembled in parallel (one closure call per row), sorted by column with duplicates
//! summed in the order the closure pushed them, so the matrix depends only on the closure and
//! never on the thread count. The sparse × dense product is parallel over rows with each row's
//! sum sequential, hence bitwise reproducible.

use faer::sparse::{SparseRowMat, SparseRowMatRef, SymbolicSparseRowMat};
use rayon::prelude::*;

/// Rows per parallel task in assembly and in [`CsrMatrix::mul_vec`]. Fixed so that the work
/// split, though irrelevant to the result, does not vary between runs.
const ROW_CHUNK: usize = 1024;

/// A sparse matrix in compressed sparse row form: within each row the column indices are
/// strictly increasing (sorted, no duplicates) and below `n_cols`.
#[derive(Clone, Debug)]
pub struct CsrMatrix {
    mat: SparseRowMat<usize, f64>,
}

/// One assembled block of consecutive rows: per-row entry counts and the concatenated entries.
struct RowBlock {
    counts: Vec<usize>,
    cols: Vec<usize>,
    vals: Vec<f64>,
}

/// Sorts `entries` by column (stable, so equal columns keep their push order), sums duplicates
/// in that order and appends the result to `block`. Panics on a column index out of range.
fn push_row(i: usize, n_cols: usize, entries: &mut [(u32, f64)], block: &mut RowBlock) {
    entries.sort_by_key(|&(c, _)| c);
    let start = block.cols.len();
    for &(c, v) in entries.iter() {
        let c = c as usize;
        assert!(
            c < n_cols,
            "row {i}: column {c} out of range (n_cols = {n_cols})"
        );
        if block.cols.len() > start && block.cols[block.cols.len() - 1] == c {
            let last = block.vals.len() - 1;
            block.vals[last] += v;
        } else {
            block.cols.push(c);
            block.vals.push(v);
        }
    }
    block.counts.push(block.cols.len() - start);
}

impl CsrMatrix {
    /// Assembles an `n_rows × n_cols` matrix, calling `row(i, &mut entries)` once for every row
    /// `i`, in parallel. `entries` arrives empty (with capacity for `row_nnz_hint` entries) and
    /// receives the row's `(column, value)` pairs in any order; repeated columns are summed.
    ///
    /// Two passes: blocks of rows are assembled in parallel into block-local buffers, then the
    /// row pointers are formed by a prefix sum and the blocks are copied in parallel into place.
    pub fn from_row_fn_rect(
        n_rows: usize,
        n_cols: usize,
        row_nnz_hint: usize,
        row: impl Fn(usize, &mut Vec<(u32, f64)>) + Sync,
    ) -> Self {
        assert!(
            n_cols <= u32::MAX as usize + 1,
            "n_cols = {n_cols} exceeds the u32 column index range"
        );
        let blocks: Vec<RowBlock> = (0..n_rows.div_ceil(ROW_CHUNK))
            .into_par_iter()
            .map(|b| {
                let rows = b * ROW_CHUNK..((b + 1) * ROW_CHUNK).min(n_rows);
                let mut block = RowBlock {
                    counts: Vec::with_capacity(rows.len()),
                    cols: Vec::with_capacity(rows.len() * row_nnz_hint),
                    vals: Vec::with_capacity(rows.len() * row_nnz_hint),
                };
                let mut entries = Vec::with_capacity(row_nnz_hint);
                for i in rows {
                    entries.clear();
                    row(i, &mut entries);
                    push_row(i, n_cols, &mut entries, &mut block);
                }
                block
            })
            .collect();

        let mut row_ptr = Vec::with_capacity(n_rows + 1);
        row_ptr.push(0usize);
        let mut nnz = 0usize;
        for block in &blocks {
            for &c in &block.counts {
                nnz += c;
                row_ptr.push(nnz);
            }
        }

        let mut col_idx = vec![0usize; nnz];
        let mut val = vec![0.0f64; nnz];
        let mut col_parts = Vec::with_capacity(blocks.len());
        let mut val_parts = Vec::with_capacity(blocks.len());
        let (mut col_rest, mut val_rest) = (col_idx.as_mut_slice(), val.as_mut_slice());
        for block in &blocks {
            let (c, cr) = col_rest.split_at_mut(block.cols.len());
            let (v, vr) = val_rest.split_at_mut(block.vals.len());
            col_parts.push(c);
            val_parts.push(v);
            col_rest = cr;
            val_rest = vr;
        }
        col_parts
            .into_par_iter()
            .zip(val_parts)
            .zip(&blocks)
            .for_each(|((c, v), block)| {
                c.copy_from_slice(&block.cols);
                v.copy_from_slice(&block.vals);
            });
        drop(blocks);

        // SAFETY: `row_ptr` has n_rows + 1 non-decreasing entries starting at 0 and ending at
        // nnz = col_idx.len(); within each row `push_row` produced strictly increasing column
        // indices, each checked to be < n_cols. These are exactly the invariants documented on
        // faer's `SymbolicSparseRowMatRef` for a sorted matrix without duplicates.
        let symbolic =
            unsafe { SymbolicSparseRowMat::new_unchecked(n_rows, n_cols, row_ptr, None, col_idx) };
        Self {
            mat: SparseRowMat::new(symbolic, val),
        }
    }

    /// Square `n × n` version of [`CsrMatrix::from_row_fn_rect`].
    pub fn from_row_fn(
        n: usize,
        row_nnz_hint: usize,
        row: impl Fn(usize, &mut Vec<(u32, f64)>) + Sync,
    ) -> Self {
        Self::from_row_fn_rect(n, n, row_nnz_hint, row)
    }

    /// Builds a matrix with `rows.len()` rows and `n_cols` columns from per-row `(column, value)`
    /// lists in any order; repeated columns are summed.
    pub fn from_rows(n_cols: usize, rows: Vec<Vec<(u32, f64)>>) -> Self {
        let hint = rows.iter().map(Vec::len).max().unwrap_or(0);
        Self::from_row_fn_rect(rows.len(), n_cols, hint, |i, e| {
            e.extend_from_slice(&rows[i])
        })
    }

    /// Number of rows.
    pub fn n_rows(&self) -> usize {
        self.mat.nrows()
    }

    /// Number of columns.
    pub fn n_cols(&self) -> usize {
        self.mat.ncols()
    }

    /// Number of stored entries (explicit zeros included).
    pub fn nnz(&self) -> usize {
        self.mat.val().len()
    }

    /// Column indices (strictly increasing) and values of row `i`.
    pub fn row(&self, i: usize) -> (&[usize], &[f64]) {
        let range = self.mat.row_range(i);
        (&self.mat.col_idx()[range.clone()], &self.mat.val()[range])
    }

    /// All stored values, row after row.
    pub fn values(&self) -> &[f64] {
        self.mat.val()
    }

    /// The diagonal `a_ii` for i < min(n_rows, n_cols); 0 where no entry is stored.
    pub fn diagonal(&self) -> Vec<f64> {
        (0..self.n_rows().min(self.n_cols()))
            .into_par_iter()
            .map(|i| {
                let (cols, vals) = self.row(i);
                cols.binary_search(&i).map_or(0.0, |k| vals[k])
            })
            .collect()
    }

    /// y = A x, parallel over rows; each row's sum is taken sequentially in column order, so the
    /// result is bitwise independent of the thread count.
    pub fn mul_vec(&self, x: &[f64], y: &mut [f64]) {
        assert_eq!(x.len(), self.n_cols(), "mul_vec: x has the wrong length");
        assert_eq!(y.len(), self.n_rows(), "mul_vec: y has the wrong length");
        let row_ptr = self.mat.row_ptr();
        let cols = self.mat.col_idx();
        let vals = self.mat.val();
        y.par_chunks_mut(ROW_CHUNK)
            .enumerate()
            .for_each(|(b, chunk)| {
                let base = b * ROW_CHUNK;
                for (k, yi) in chunk.iter_mut().enumerate() {
                    let i = base + k;
                    let range = row_ptr[i]..row_ptr[i + 1];
                    let mut s = 0.0;
                    for (&c, &v) in cols[range.clone()].iter().zip(&vals[range]) {
                        s += v * x[c];
                    }
                    *yi = s;
                }
            });
    }

    /// The underlying faer matrix (for faer's sparse solvers and matrix-free operators).
    pub fn as_faer(&self) -> SparseRowMatRef<'_, usize, f64> {
        self.mat.as_ref()
    }

    /// Consumes the matrix, returning the underlying faer matrix.
    pub fn into_faer(self) -> SparseRowMat<usize, f64> {
        self.mat
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::sparse::linalg::matmul::sparse_dense_matmul;
    use faer::{Accum, Mat, Par};

    fn pseudo_random_matrix(n: usize) -> CsrMatrix {
        CsrMatrix::from_row_fn(n, 8, |i, e| {
            e.push((i as u32, 4.0 + (i % 7) as f64));
            for k in 1..6u64 {
                let j = ((i as u64 * 2_654_435_761 + k * 40_503) % n as u64) as u32;
                e.push((j, ((i as f64) * 0.37 + k as f64).sin()));
            }
        })
    }

    #[test]
    fn assembly_sorts_and_sums_duplicates() {
        let a = CsrMatrix::from_rows(
            4,
            vec![
                vec![(3, 1.0), (0, 2.0), (3, 0.5)],
                vec![],
                vec![(2, -1.0), (1, 4.0), (2, -1.0), (2, 3.0)],
            ],
        );
        assert_eq!(a.n_rows(), 3);
        assert_eq!(a.n_cols(), 4);
        assert_eq!(a.nnz(), 4);
        assert_eq!(a.row(0), (&[0usize, 3][..], &[2.0, 1.5][..]));
        assert_eq!(a.row(1), (&[][..], &[][..]));
        assert_eq!(a.row(2), (&[1usize, 2][..], &[4.0, 1.0][..]));
        assert_eq!(a.diagonal(), vec![2.0, 0.0, 1.0]);
        let t = a.as_faer().to_dense();
        assert_eq!(t[(0, 3)], 1.5);
        assert_eq!(t[(2, 2)], 1.0);
    }

    #[test]
    #[should_panic(expected = "out of range")]
    fn assembly_rejects_out_of_range_columns() {
        CsrMatrix::from_rows(2, vec![vec![(2, 1.0)]]);
    }

    #[test]
    fn assembly_spanning_many_blocks_matches_from_rows() {
        let n = 3 * ROW_CHUNK + 17;
        let a = pseudo_random_matrix(n);
        let rows: Vec<Vec<(u32, f64)>> = (0..n)
            .map(|i| {
                let (c, v) = a.row(i);
                c.iter()
                    .rev()
                    .map(|&c| c as u32)
                    .zip(v.iter().rev().copied())
                    .collect()
            })
            .collect();
        let b = CsrMatrix::from_rows(n, rows);
        assert_eq!(a.as_faer().row_ptr(), b.as_faer().row_ptr());
        assert_eq!(a.as_faer().col_idx(), b.as_faer().col_idx());
        assert_eq!(a.values(), b.values());
    }

    #[test]
    fn mul_vec_matches_faer_sparse_dense_product() {
        let n = 5000;
        let a = pseudo_random_matrix(n);
        let x: Vec<f64> = (0..n).map(|i| ((i as f64) * 0.11).cos()).collect();
        let mut y = vec![0.0; n];
        a.mul_vec(&x, &mut y);

        let xm = Mat::<f64>::from_fn(n, 1, |i, _| x[i]);
        let mut ym = Mat::<f64>::zeros(n, 1);
        sparse_dense_matmul(
            ym.as_mut(),
            Accum::Replace,
            a.as_faer(),
            xm.as_ref(),
            1.0,
            Par::Seq,
        );
        for i in 0..n {
            let scale = 1.0 + y[i].abs();
            assert!(
                (y[i] - ym[(i, 0)]).abs() <= 1e-13 * scale,
                "row {i}: {} vs {}",
                y[i],
                ym[(i, 0)]
            );
        }
    }

    #[test]
    fn assembly_and_mul_vec_are_thread_count_independent() {
        let n = 4 * ROW_CHUNK + 3;
        let x: Vec<f64> = (0..n).map(|i| ((i as f64) * 0.7).sin()).collect();
        let run = |threads| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| {
                    let a = pseudo_random_matrix(n);
                    let mut y = vec![0.0; n];
                    a.mul_vec(&x, &mut y);
                    (a.values().to_vec(), y)
                })
        };
        let (v1, y1) = run(1);
        let (v2, y2) = run(2);
        assert!(v1.iter().zip(&v2).all(|(a, b)| a.to_bits() == b.to_bits()));
        assert!(y1.iter().zip(&y2).all(|(a, b)| a.to_bits() == b.to_bits()));
    }
}
