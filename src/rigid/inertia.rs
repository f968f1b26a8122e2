//! The inertia of a rigid body about its centre of mass, in the body frame, kept as principal
//! moments and the rotation from the principal axes to the body frame (the form the splitting
//! of [`super::rotation`] needs).

use nalgebra::{Matrix3, Rotation3, SymmetricEigen, UnitQuaternion, Vector3};

/// Principal moments (kg m², or kg m²/m per unit depth in 2D) and principal axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inertia {
    /// I₁, I₂, I₃ about the principal axes.
    pub moments: Vector3<f64>,
    /// Rotation taking the principal axes e₁, e₂, e₃ to the body frame.
    pub axes: UnitQuaternion<f64>,
}

impl Inertia {
    /// A 2D body's moment about y. Only the y moment is ever used (a planar body turns about y
    /// alone); the stand-in is isotropic so that the tensor stays well defined.
    pub fn planar(i_y: f64) -> Self {
        Self::principal(Vector3::repeat(i_y), UnitQuaternion::identity())
    }

    pub fn principal(moments: Vector3<f64>, axes: UnitQuaternion<f64>) -> Self {
        assert!(
            moments.iter().all(|&i| i > 0.0 && i.is_finite()),
            "principal moments must be positive, got {moments:?}"
        );
        Inertia { moments, axes }
    }

    /// From a symmetric positive-definite tensor in the body frame (e.g. the mesh's
    /// `geometry::mass::MassProperties::inertia`), by its eigen-decomposition.
    pub fn from_tensor(tensor: &Matrix3<f64>) -> Self {
        let eig = SymmetricEigen::new(*tensor);
        let mut v = eig.eigenvectors;
        if v.determinant() < 0.0 {
            v.column_mut(2).neg_mut();
        }
        let axes = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(v));
        Self::principal(eig.eigenvalues, axes)
    }

    /// The tensor in the body frame, A diag(I) Aᵀ.
    pub fn tensor(&self) -> Matrix3<f64> {
        let a = self.axes.to_rotation_matrix();
        a.matrix() * Matrix3::from_diagonal(&self.moments) * a.matrix().transpose()
    }

    /// The inverse tensor in the world frame for a body at orientation q: R A diag(1/I) Aᵀ Rᵀ.
    pub fn inverse_world(&self, orientation: &UnitQuaternion<f64>) -> Matrix3<f64> {
        let r = (orientation * self.axes).to_rotation_matrix();
        let inv = Matrix3::from_diagonal(&self.moments.map(|i| 1.0 / i));
        r.matrix() * inv * r.matrix().transpose()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tensor_survives_the_eigen_decomposition() {
        let t = Matrix3::new(4.0, 0.5, -0.3, 0.5, 3.0, 0.2, -0.3, 0.2, 2.0);
        let i = Inertia::from_tensor(&t);
        // Round-off of a 3×3 Jacobi eigen-solve: a few ulps of the largest moment.
        assert!(
            (i.tensor() - t).abs().max() < 1e-14 * 4.0,
            "{}",
            i.tensor() - t
        );
        let q = UnitQuaternion::from_scaled_axis(Vector3::new(0.3, -0.2, 0.9));
        let r = q.to_rotation_matrix();
        let world = r.matrix() * t * r.matrix().transpose();
        let product = i.inverse_world(&q) * world;
        assert!((product - Matrix3::identity()).abs().max() < 1e-14);
    }
}
