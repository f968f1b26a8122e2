//! Preconditioners of the BiCGSTAB solve: Jacobi (diagonal) and ILU(0), the incomplete LU
//! factorisation on the matrix's own sparsity pattern (Saad, Iterative Methods for Sparse
//! Linear Systems, 2nd ed., Algorithm 10.4, IKJ variant). ILU(0) costs a sequential forward and
//! backward sweep per application but cuts the iteration count; BENCHMARKS.md has the trade.

use crate::linalg::CsrMatrix;
use rayon::prelude::*;
use serde::Deserialize;

/// Which preconditioner the PPE solve uses (`simulate.solver.preconditioner`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PreconditionerKind {
    Jacobi,
    /// The default: 4.4× fewer iterations than Jacobi on the dam break at d₀ = 0.02, 1.6× less
    /// solve time (BENCHMARKS.md).
    #[default]
    Ilu0,
}

/// A built preconditioner M; `apply` computes M⁻¹ v.
pub enum Preconditioner {
    /// 1/diag(A), 1 where the diagonal is zero or missing.
    Jacobi(Vec<f64>),
    /// L (unit lower, strictly below `diag`) and U (from `diag` on) in one CSR copy of A.
    Ilu0 {
        row_ptr: Vec<usize>,
        cols: Vec<usize>,
        vals: Vec<f64>,
        diag: Vec<usize>,
    },
}

impl Preconditioner {
    /// Build the preconditioner; the count of rows with a zero or missing diagonal, which make
    /// ILU(0) fall back to Jacobi.
    pub fn build(a: &CsrMatrix, kind: PreconditionerKind) -> (Self, usize) {
        let mut inv_diag = a.diagonal();
        let zero = inv_diag.par_iter().filter(|&&d| d == 0.0).count();
        inv_diag
            .par_iter_mut()
            .for_each(|d| *d = if *d == 0.0 { 1.0 } else { 1.0 / *d });
        if kind == PreconditionerKind::Jacobi || zero > 0 {
            return (Preconditioner::Jacobi(inv_diag), zero);
        }
        match ilu0(a) {
            Some(p) => (p, 0),
            None => (Preconditioner::Jacobi(inv_diag), 0),
        }
    }

    /// out = M⁻¹ v.
    pub fn apply(&self, v: &[f64], out: &mut [f64]) {
        match self {
            Preconditioner::Jacobi(inv) => {
                out.par_iter_mut()
                    .enumerate()
                    .for_each(|(i, o)| *o = inv[i] * v[i]);
            }
            Preconditioner::Ilu0 {
                row_ptr,
                cols,
                vals,
                diag,
            } => {
                let n = diag.len();
                for i in 0..n {
                    let mut s = v[i];
                    for k in row_ptr[i]..diag[i] {
                        s -= vals[k] * out[cols[k]];
                    }
                    out[i] = s;
                }
                for i in (0..n).rev() {
                    let mut s = out[i];
                    for k in diag[i] + 1..row_ptr[i + 1] {
                        s -= vals[k] * out[cols[k]];
                    }
                    out[i] = s / vals[diag[i]];
                }
            }
        }
    }
}

/// ILU(0) of a square matrix with sorted rows; None on a zero pivot.
fn ilu0(a: &CsrMatrix) -> Option<Preconditioner> {
    let n = a.n_rows();
    let mut row_ptr = Vec::with_capacity(n + 1);
    let mut cols = Vec::with_capacity(a.nnz());
    let mut vals = Vec::with_capacity(a.nnz());
    let mut diag = Vec::with_capacity(n);
    row_ptr.push(0);
    for i in 0..n {
        let (c, v) = a.row(i);
        diag.push(row_ptr[i] + c.iter().position(|&j| j == i)?);
        cols.extend_from_slice(c);
        vals.extend_from_slice(v);
        row_ptr.push(cols.len());
    }
    // Where each column of row i sits in `vals` (NONE elsewhere): row k of U is subtracted by
    // look-up instead of a merge of the two rows (Saad's work array jw). The same updates in
    // the same order, but a row of the 3D PPE holds ~115 entries, and the merge visited both
    // rows for each of its ~57 k: the 3D bore's solve phase took 1.37x as long (BENCHMARKS.md).
    const NONE: usize = usize::MAX;
    let mut at = vec![NONE; n];
    for i in 0..n {
        let row = row_ptr[i]..row_ptr[i + 1];
        for p in row.clone() {
            at[cols[p]] = p;
        }
        for kk in row_ptr[i]..diag[i] {
            let k = cols[kk];
            let pivot = vals[diag[k]];
            if pivot == 0.0 || !pivot.is_finite() {
                return None;
            }
            vals[kk] /= pivot;
            let lik = vals[kk];
            // Row i, columns after k, minus l_ik times row k of U, on row i's pattern only.
            for q in diag[k] + 1..row_ptr[k + 1] {
                let p = at[cols[q]];
                if p != NONE {
                    vals[p] -= lik * vals[q];
                }
            }
        }
        for p in row {
            at[cols[p]] = NONE;
        }
        if vals[diag[i]] == 0.0 || !vals[diag[i]].is_finite() {
            return None;
        }
    }
    Some(Preconditioner::Ilu0 {
        row_ptr,
        cols,
        vals,
        diag,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ILU(0) by its definition on a dense copy (IKJ, updates only where A has an entry)
    /// against the sparse factor, bit for bit, on a scattered non-symmetric pattern.
    #[test]
    fn ilu0_matches_the_dense_definition_on_a_scattered_pattern() {
        let n = 60;
        let entry = |i: usize, j: usize| -> Option<f64> {
            let h = (i * 7919 + j * 104_729) % 97;
            if i == j {
                Some(20.0 + (i % 5) as f64)
            } else if h < 12 {
                Some(-1.0 - (h as f64) / 10.0)
            } else {
                None
            }
        };
        let rows: Vec<Vec<(u32, f64)>> = (0..n)
            .map(|i| {
                (0..n)
                    .filter_map(|j| entry(i, j).map(|v| (j as u32, v)))
                    .collect()
            })
            .collect();
        let a = CsrMatrix::from_rows(n, rows);
        let mut d: Vec<Vec<f64>> = (0..n)
            .map(|i| (0..n).map(|j| entry(i, j).unwrap_or(0.0)).collect())
            .collect();
        for i in 1..n {
            for k in 0..i {
                if entry(i, k).is_none() {
                    continue;
                }
                d[i][k] /= d[k][k];
                for j in k + 1..n {
                    if entry(i, j).is_some() {
                        d[i][j] -= d[i][k] * d[k][j];
                    }
                }
            }
        }
        let Some(Preconditioner::Ilu0 {
            row_ptr,
            cols,
            vals,
            ..
        }) = ilu0(&a)
        else {
            panic!("no ILU(0)");
        };
        assert!(
            vals.len() > 3 * n,
            "pattern too sparse to test: {}",
            vals.len()
        );
        for i in 0..n {
            for p in row_ptr[i]..row_ptr[i + 1] {
                assert_eq!(vals[p], d[i][cols[p]], "({i}, {})", cols[p]);
            }
        }
    }

    /// On a tridiagonal matrix ILU(0) is the exact LU: M⁻¹ A x = x.
    #[test]
    fn ilu0_is_exact_on_a_tridiagonal_matrix() {
        let n = 50;
        let a = CsrMatrix::from_rows(
            n,
            (0..n)
                .map(|i| {
                    let mut r = vec![(i as u32, 2.5)];
                    if i > 0 {
                        r.push(((i - 1) as u32, -1.0));
                    }
                    if i + 1 < n {
                        r.push(((i + 1) as u32, -1.2));
                    }
                    r
                })
                .collect(),
        );
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.3).sin()).collect();
        let mut ax = vec![0.0; n];
        a.mul_vec(&x, &mut ax);
        let (m, zero) = Preconditioner::build(&a, PreconditionerKind::Ilu0);
        assert_eq!(zero, 0);
        assert!(matches!(m, Preconditioner::Ilu0 { .. }));
        let mut y = vec![0.0; n];
        m.apply(&ax, &mut y);
        for i in 0..n {
            assert!((y[i] - x[i]).abs() < 1e-12, "{i}: {} vs {}", y[i], x[i]);
        }
    }
}
