//! The outflow plane (issue #6): the downstream boundary of a case. Fluid particles that have
//! crossed x = `outflow.x` at the end of a step are deleted, the volume they carry counted by
//! `scenario::flow`. What lies beyond the plane is no water, so the plane acts as a free
//! overfall (zero pressure on the water's downstream face) and nothing reflects from it.

use crate::particles::WATER;
use crate::Vector;

/// Which fluid particles stay: those at or upstream of the plane x = `plane`, and every
/// particle of a PMS body (`body` tag not [`WATER`]: a body is not cut by the plane).
pub fn keep<const D: usize>(pos: &[Vector<D>], body: &[u16], plane: f64) -> Vec<bool> {
    pos.iter()
        .zip(body)
        .map(|(x, &b)| x[0] <= plane || b != WATER)
        .collect()
}
