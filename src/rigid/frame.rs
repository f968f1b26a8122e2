//! Angular quantities of a D-dimensional body, always as 3D vectors.
//!
//! A 2D body lives in the x–z plane (ARCHITECTURE.md): a point (x, z) is lifted to (x, 0, z),
//! and its rotation, angular velocity, angular momentum and torque are vectors along y. With
//! the 3D cross product of lifted vectors the 2D formulas come out with the sign of M_y in a 3D
//! section: τ_y = r_z F_x − r_x F_z, and v = ω × r = (ω_y r_z, −ω_y r_x), so a positive
//! rotation turns +z towards +x (the top of a girder moves downstream).

use crate::particles::to_xyz;
use crate::Vector;
use nalgebra::Vector3;

/// (x, z) → (x, 0, z) in 2D; the identity in 3D.
pub fn lift<const D: usize>(v: &Vector<D>) -> Vector3<f64> {
    Vector3::from(to_xyz(v))
}

/// The in-plane part of a 3D vector: (x, y, z) → (x, z) in 2D; the identity in 3D.
pub fn project<const D: usize>(v: &Vector3<f64>) -> Vector<D> {
    let mut out = Vector::<D>::zeros();
    match D {
        2 => {
            out[0] = v.x;
            out[1] = v.z;
        }
        3 => out.copy_from_slice(v.as_slice()),
        _ => panic!("dimension must be 2 or 3"),
    }
    out
}

/// r × f of two D-vectors, as a 3D vector (along y in 2D).
pub fn moment<const D: usize>(r: &Vector<D>, f: &Vector<D>) -> Vector3<f64> {
    lift(r).cross(&lift(f))
}

/// ω × r for a D-vector r: the velocity of a point at offset r of a body rotating at ω.
pub fn spin<const D: usize>(omega: &Vector3<f64>, r: &Vector<D>) -> Vector<D> {
    project(&omega.cross(&lift(r)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn planar_torque_and_velocity_follow_the_y_axis_convention() {
        let r = Vector::<2>::new(0.0, 1.0);
        let f = Vector::<2>::new(2.0, 0.0);
        // A push in +x above the centre turns +z towards +x: τ_y = r_z F_x > 0.
        assert_eq!(moment(&r, &f), Vector3::new(0.0, 2.0, 0.0));
        let v = spin(&Vector3::new(0.0, 3.0, 0.0), &r);
        assert_eq!(v, Vector::<2>::new(3.0, 0.0));
        assert_eq!(
            project::<3>(&lift(&Vector::<3>::new(1.0, 2.0, 3.0)))[1],
            2.0
        );
    }
}
