//! Deterministic parallel reductions: fixed-size chunks, each reduced sequentially, partial
//! results combined in chunk order. The result depends only on the data and CHUNK, never on the
//! thread count or scheduling, so runs are bitwise reproducible (DESIGN §5).

use rayon::prelude::*;

/// Elements per chunk. Fixed: changing it changes rounding, not correctness.
pub const CHUNK: usize = 4096;

/// Σ f(i) for i in 0..n.
pub fn sum(n: usize, f: impl Fn(usize) -> f64 + Sync) -> f64 {
    let parts: Vec<f64> = (0..n.div_ceil(CHUNK))
        .into_par_iter()
        .map(|c| {
            let end = ((c + 1) * CHUNK).min(n);
            let mut s = 0.0;
            for i in c * CHUNK..end {
                s += f(i);
            }
            s
        })
        .collect();
    parts.iter().sum()
}

/// Dot product of two equal-length slices.
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    debug_assert_eq!(a.len(), b.len());
    sum(a.len(), |i| a[i] * b[i])
}

/// max f(i) for i in 0..n (0 when n = 0); NaN propagates so that blow-ups are seen.
pub fn max(n: usize, f: impl Fn(usize) -> f64 + Sync) -> f64 {
    let parts: Vec<f64> = (0..n.div_ceil(CHUNK))
        .into_par_iter()
        .map(|c| {
            let end = ((c + 1) * CHUNK).min(n);
            let mut m = 0.0f64;
            for i in c * CHUNK..end {
                let v = f(i);
                if v.is_nan() || v > m {
                    m = v;
                }
                if m.is_nan() {
                    break;
                }
            }
            m
        })
        .collect();
    parts.into_iter().fold(0.0, |m, v| {
        if v.is_nan() || m.is_nan() {
            f64::NAN
        } else {
            m.max(v)
        }
    })
}

/// Σ of vector-valued f(i), component-wise, deterministic.
pub fn sum_vec<const D: usize>(
    n: usize,
    f: impl Fn(usize) -> crate::Vector<D> + Sync,
) -> crate::Vector<D> {
    let parts: Vec<crate::Vector<D>> = (0..n.div_ceil(CHUNK))
        .into_par_iter()
        .map(|c| {
            let end = ((c + 1) * CHUNK).min(n);
            let mut s = crate::Vector::<D>::zeros();
            for i in c * CHUNK..end {
                s += f(i);
            }
            s
        })
        .collect();
    parts.iter().fold(crate::Vector::<D>::zeros(), |a, b| a + b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sum_is_independent_of_thread_count() {
        let data: Vec<f64> = (0..100_000)
            .map(|i| ((i as f64) * 0.37).sin() * 1e3)
            .collect();
        let run = |threads| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| sum(data.len(), |i| data[i]))
        };
        let a = run(1);
        assert_eq!(a.to_bits(), run(2).to_bits());
        assert_eq!(a.to_bits(), run(7).to_bits());
        let naive: f64 = data.iter().sum();
        assert!((a - naive).abs() < 1e-6 * naive.abs().max(1.0));
    }

    #[test]
    fn max_propagates_nan() {
        let v = [1.0, f64::NAN, 3.0];
        assert!(max(3, |i| v[i]).is_nan());
        assert_eq!(max(2, |i| [1.0, 3.0][i]), 3.0);
        assert_eq!(max(0, |_| 1.0), 0.0);
    }
}
