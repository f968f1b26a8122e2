//! Inverses of the small D×D matrices of kernel corrections, by cofactors (D = 2, 3).

use crate::Matrix;

/// det(m) for D = 2 or 3.
pub fn determinant<const D: usize>(m: &Matrix<D>) -> f64 {
    match D {
        2 => m[(0, 0)] * m[(1, 1)] - m[(0, 1)] * m[(1, 0)],
        3 => {
            m[(0, 0)] * (m[(1, 1)] * m[(2, 2)] - m[(1, 2)] * m[(2, 1)])
                - m[(0, 1)] * (m[(1, 0)] * m[(2, 2)] - m[(1, 2)] * m[(2, 0)])
                + m[(0, 2)] * (m[(1, 0)] * m[(2, 1)] - m[(1, 1)] * m[(2, 0)])
        }
        _ => panic!("dimension must be 2 or 3"),
    }
}

/// m⁻¹, or None when |det m| < min_det.
pub fn inverse<const D: usize>(m: &Matrix<D>, min_det: f64) -> Option<Matrix<D>> {
    let det = determinant(m);
    if det.is_nan() || det.abs() < min_det {
        return None;
    }
    let mut inv = Matrix::<D>::zeros();
    match D {
        2 => {
            inv[(0, 0)] = m[(1, 1)];
            inv[(0, 1)] = -m[(0, 1)];
            inv[(1, 0)] = -m[(1, 0)];
            inv[(1, 1)] = m[(0, 0)];
        }
        _ => {
            for r in 0..3 {
                for c in 0..3 {
                    let (r1, r2) = ((c + 1) % 3, (c + 2) % 3);
                    let (c1, c2) = ((r + 1) % 3, (r + 2) % 3);
                    inv[(r, c)] = m[(r1, c1)] * m[(r2, c2)] - m[(r1, c2)] * m[(r2, c1)];
                }
            }
        }
    }
    Some(inv / det)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverses_multiply_to_identity() {
        let a = Matrix::<2>::new(2.0, 1.0, 0.5, 3.0);
        let b = Matrix::<3>::new(2.0, 1.0, 0.0, 0.5, 3.0, 1.0, 0.2, 0.1, 4.0);
        assert!((inverse(&a, 1e-12).unwrap() * a - Matrix::<2>::identity()).norm() < 1e-14);
        assert!((inverse(&b, 1e-12).unwrap() * b - Matrix::<3>::identity()).norm() < 1e-14);
        assert!(inverse(&Matrix::<2>::new(1.0, 2.0, 2.0, 4.0), 1e-12).is_none());
        assert!((determinant(&b) - b.determinant()).abs() < 1e-12);
    }
}
