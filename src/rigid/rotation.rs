//! Torque-free rotation over one step, the drift of the symplectic Euler step of
//! [`super::body`].
//!
//! 3D: the splitting of A. Dullweber, B. Leimkuhler and R. McLachlan, "Symplectic splitting
//! methods for rigid body molecular dynamics", J. Chem. Phys. 107 (1997) 5840 (also Hairer,
//! Lubich & Wanner, *Geometric Numerical Integration*, 2nd ed., §VII.4.1). The kinetic energy
//! T = Σ_k L_k²/(2 I_k) of the body-frame angular momentum L_b is split into its three terms;
//! each term's flow solves Euler's equations dL_b/dt = L_b × ω_b with ω_b = (L_k/I_k) e_k
//! exactly: a rotation of the body about its principal axis e_k by θ = h L_k/I_k, which is the
//! exponential map exp(θ e_k / 2) applied to the orientation quaternion, and L_b turned by −θ.
//! The symmetric composition x(h/2) y(h/2) z(h) y(h/2) x(h/2) is second order, symplectic and
//! time-reversible: the world angular momentum L = R L_b is conserved to round-off by every
//! sub-step and the energy error stays bounded instead of drifting. The quaternion is
//! normalised after each step.
//!
//! 2D: rotation about y alone, q ← q exp(h (L_y/I_y) ŷ / 2): exact for a planar body.

use super::inertia::Inertia;
use nalgebra::{UnitQuaternion, Vector3};

/// The orientation after a torque-free step of `dt` at world angular momentum `l`.
pub fn free_rotation(
    q: &UnitQuaternion<f64>,
    l: &Vector3<f64>,
    inertia: &Inertia,
    dt: f64,
) -> UnitQuaternion<f64> {
    let mut frame = q * inertia.axes;
    let mut l_b = frame.inverse_transform_vector(l);
    for (k, h) in [(0, 0.5), (1, 0.5), (2, 1.0), (1, 0.5), (0, 0.5)] {
        let angle = h * dt * l_b[k] / inertia.moments[k];
        if angle != 0.0 {
            let turn = UnitQuaternion::from_axis_angle(&Vector3::ith_axis(k), angle);
            frame *= turn;
            l_b = turn.inverse_transform_vector(&l_b);
        }
    }
    let mut next = frame * inertia.axes.inverse();
    next.renormalize();
    next
}

/// The orientation of a planar body after a step of `dt` at angular momentum L_y.
pub fn planar_rotation(
    q: &UnitQuaternion<f64>,
    l_y: f64,
    i_y: f64,
    dt: f64,
) -> UnitQuaternion<f64> {
    let mut next = q * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), dt * l_y / i_y);
    next.renormalize();
    next
}
