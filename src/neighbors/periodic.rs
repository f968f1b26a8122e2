//! Periodic boundary description: per axis, either open or periodic on a half-open interval.

use crate::Vector;

/// For each axis, `None` (open) or `Some((lo, hi))`: periodic with period `hi - lo` on
/// `[lo, hi)`. Periodic bounds must be finite with `lo < hi`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Periodicity<const D: usize> {
    pub axes: [Option<(f64, f64)>; D],
}

impl<const D: usize> Default for Periodicity<D> {
    fn default() -> Self {
        Self::none()
    }
}

impl<const D: usize> Periodicity<D> {
    /// No periodic axis.
    pub fn none() -> Self {
        Periodicity { axes: [None; D] }
    }

    /// The same periodicity with `axis` made periodic on `[lo, hi)`.
    pub fn with_axis(mut self, axis: usize, lo: f64, hi: f64) -> Self {
        self.axes[axis] = Some((lo, hi));
        self
    }

    /// True when no axis is periodic.
    pub fn is_none(&self) -> bool {
        self.axes.iter().all(Option::is_none)
    }

    /// `a − b`, on periodic axes reduced to the nearest image: a component `d` with
    /// |d| > L/2 becomes `d − L·round(d/L)`. A component with |d| ≤ L/2 is returned
    /// unchanged (bitwise), so open and periodic runs agree away from the seams.
    #[inline]
    pub fn displacement(&self, a: &Vector<D>, b: &Vector<D>) -> Vector<D> {
        let mut d = a - b;
        for (k, axis) in self.axes.iter().enumerate() {
            if let Some((lo, hi)) = *axis {
                let l = hi - lo;
                if d[k].abs() > 0.5 * l {
                    d[k] -= l * (d[k] / l).round();
                }
            }
        }
        d
    }

    /// `x` with each periodic component moved by a whole number of periods into `[lo, hi)`.
    /// Components already inside are returned unchanged.
    pub fn wrap(&self, x: &Vector<D>) -> Vector<D> {
        let mut y = *x;
        for (k, axis) in self.axes.iter().enumerate() {
            if let Some((lo, hi)) = *axis {
                if !(lo..hi).contains(&y[k]) {
                    let w = lo + (y[k] - lo).rem_euclid(hi - lo);
                    // Rounding can land exactly on `hi` (e.g. for a tiny negative offset).
                    y[k] = if w >= hi || w < lo { lo } else { w };
                }
            }
        }
        y
    }
}
