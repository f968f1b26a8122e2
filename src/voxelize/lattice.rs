//! The particle lattice shared by fluid and walls.

use crate::Vector;

/// The lattice: points o + (i + ½) d₀, o = the first region's lower corner.
pub struct Lattice<const D: usize> {
    pub origin: Vector<D>,
    pub d0: f64,
}

impl<const D: usize> Lattice<D> {
    pub fn index_range(&self, lo: f64, hi: f64, axis: usize) -> std::ops::Range<i64> {
        // Points whose cell [x − d₀/2, x + d₀/2] lies in [lo, hi], with a rounding tolerance.
        let eps = 1e-9;
        let a = ((lo - self.origin[axis]) / self.d0 - eps).ceil() as i64;
        let b = ((hi - self.origin[axis]) / self.d0 + eps).floor() as i64;
        a..b.max(a)
    }

    pub fn point(&self, idx: &[i64; 3]) -> Vector<D> {
        Vector::<D>::from_fn(|k, _| self.origin[k] + (idx[k] as f64 + 0.5) * self.d0)
    }

    /// Every lattice index in the box [lo, hi], in lexicographic order (last axis fastest).
    pub fn points_in(&self, lo: &Vector<D>, hi: &Vector<D>) -> Vec<[i64; 3]> {
        let ranges: Vec<_> = (0..D).map(|k| self.index_range(lo[k], hi[k], k)).collect();
        let mut out = Vec::new();
        if ranges.iter().any(|r| r.is_empty()) {
            return out;
        }
        let mut idx = [0i64; 3];
        for k in 0..D {
            idx[k] = ranges[k].start;
        }
        loop {
            out.push(idx);
            let mut k = D;
            loop {
                if k == 0 {
                    return out;
                }
                k -= 1;
                idx[k] += 1;
                if idx[k] < ranges[k].end {
                    break;
                }
                idx[k] = ranges[k].start;
            }
        }
    }
}
