//! A body's pose and velocity frozen for one step, to place many body-frame offsets at once:
//! the coupling moves every wall particle and virtual marker of a body each step, so the
//! rotation matrix and ω are computed once here instead of once a particle.

use super::body::RigidBody;
use super::frame::spin;
use crate::{Matrix, Vector};
use nalgebra::Vector3;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement<const D: usize> {
    pub position: Vector<D>,
    /// R in D dimensions (2D: the x–z block of the rotation about y).
    pub rotation: Matrix<D>,
    pub velocity: Vector<D>,
    pub omega: Vector3<f64>,
}

impl<const D: usize> Placement<D> {
    pub fn of(body: &RigidBody<D>) -> Self {
        let r = body.orientation.to_rotation_matrix();
        let axes: [usize; D] = std::array::from_fn(|k| if D == 2 { 2 * k } else { k });
        Placement {
            position: body.position,
            rotation: Matrix::from_fn(|i, j| r[(axes[i], axes[j])]),
            velocity: body.velocity,
            omega: body.angular_velocity(),
        }
    }

    /// X + R r_b.
    pub fn world_point(&self, r_body: &Vector<D>) -> Vector<D> {
        self.position + self.rotation * r_body
    }

    /// V + ω × R r_b.
    pub fn point_velocity(&self, r_body: &Vector<D>) -> Vector<D> {
        self.velocity + spin(&self.omega, &(self.rotation * r_body))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rigid::Inertia;
    use nalgebra::{Matrix3, UnitQuaternion};

    /// The snapshot agrees with the body's own per-point functions (to round-off of one 3×3
    /// product) in both dimensions.
    #[test]
    fn placement_matches_the_body() {
        let mut b2 = RigidBody::new(3.0, Inertia::planar(2.0), Vector::<2>::new(1.0, 2.0));
        b2.orientation = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 0.7);
        b2.velocity = Vector::<2>::new(0.5, -0.25);
        b2.set_angular_velocity(&Vector3::new(0.0, 1.5, 0.0));
        let p = Placement::of(&b2);
        let r = Vector::<2>::new(0.3, -0.8);
        assert!((p.world_point(&r) - b2.world_point(&r)).norm() < 1e-15);
        assert!((p.point_velocity(&r) - b2.point_velocity(&r)).norm() < 1e-15);

        let t = Matrix3::new(4.0, 0.5, -0.3, 0.5, 3.0, 0.2, -0.3, 0.2, 2.0);
        let mut b3 = RigidBody::new(
            3.0,
            Inertia::from_tensor(&t),
            Vector::<3>::new(1.0, 2.0, 3.0),
        );
        b3.orientation = UnitQuaternion::from_scaled_axis(Vector3::new(0.3, -0.2, 0.9));
        b3.velocity = Vector::<3>::new(0.5, -0.25, 0.1);
        b3.set_angular_velocity(&Vector3::new(0.4, 1.5, -0.7));
        let p = Placement::of(&b3);
        let r = Vector::<3>::new(0.3, -0.8, 0.4);
        assert!((p.world_point(&r) - b3.world_point(&r)).norm() < 1e-14);
        assert!((p.point_velocity(&r) - b3.point_velocity(&r)).norm() < 1e-14);
    }
}
