//! Mass properties of a moving solid from its geometry and density: a box analytically, a
//! mesh by the divergence theorem (geometry::mass, Eberly 2002), a 2D section by its polygon
//! (per metre of depth). The body frame has its origin at the centre of mass.

use crate::config::model::Solid;
use crate::rigid::Inertia;
use crate::Vector;
use nalgebra::{Matrix3, Vector3};

/// Mass [kg; kg/m in 2D], centre of mass and inertia about it.
pub struct BodyMass<const D: usize> {
    pub mass: f64,
    pub centre: Vector<D>,
    pub inertia: Inertia,
}

pub fn body_mass<const D: usize>(solid: &Solid, density: f64) -> BodyMass<D> {
    let v = |c: &[f64]| Vector::<D>::from_iterator(c.iter().copied());
    match solid {
        Solid::Box { min, max } => {
            let (lo, hi) = (v(min), v(max));
            let size = hi - lo;
            let mass = density * size.product();
            let side = |k: usize| if k < D { size[k] } else { 0.0 };
            // A box of sides a, b, c: I_xx = m (b² + c²)/12 (2D: only I_y, of the x–z sides).
            let (a, b, c) = match D {
                2 => (side(0), 0.0, side(1)),
                _ => (side(0), side(1), side(2)),
            };
            let moments = Vector3::new(b * b + c * c, a * a + c * c, a * a + b * b) * (mass / 12.0);
            BodyMass {
                mass,
                centre: (lo + hi) * 0.5,
                inertia: match D {
                    2 => Inertia::planar(moments.y),
                    _ => Inertia::from_tensor(&Matrix3::from_diagonal(&moments)),
                },
            }
        }
        Solid::Mesh(wall) => match &wall.geometry.section {
            Some(section) if D == 2 => {
                let m = section.mass_properties(density);
                BodyMass {
                    mass: m.mass_per_depth,
                    centre: v(&m.centre),
                    inertia: Inertia::planar(m.inertia_y_per_depth),
                }
            }
            _ => {
                let m = wall.geometry.solid.mass_properties(density);
                let t = Matrix3::from_fn(|i, j| m.inertia[i][j]);
                BodyMass {
                    mass: m.mass,
                    centre: v(&m.centre),
                    inertia: Inertia::from_tensor(&t),
                }
            }
        },
        Solid::Tank { .. } | Solid::Plane { .. } => {
            unreachable!("config::body admits bodies on boxes and meshes only")
        }
    }
}

/// The vertices of the solid's outline (box corners, section or mesh vertices): the points
/// a `ground` support puts in contact with the floor.
pub fn outline<const D: usize>(solid: &Solid) -> Vec<Vector<D>> {
    let v = |c: &[f64]| Vector::<D>::from_iterator(c.iter().copied());
    match solid {
        Solid::Box { min, max } => (0..1usize << D)
            .map(|corner| {
                Vector::<D>::from_fn(|k, _| if corner >> k & 1 == 1 { max[k] } else { min[k] })
            })
            .collect(),
        Solid::Mesh(wall) => match &wall.geometry.section {
            Some(section) if D == 2 => section.segments.iter().map(|s| v(&s.a)).collect(),
            _ => wall
                .geometry
                .solid
                .mesh
                .vertices
                .iter()
                .map(|x| v(x))
                .collect(),
        },
        Solid::Tank { .. } | Solid::Plane { .. } => Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 2 × 1 box of density 3 in 2D: m = 6 per metre, I_y = m (a² + c²)/12 = 2.5.
    #[test]
    fn box_mass_and_inertia() {
        let b = Solid::Box {
            min: vec![0.0, 0.0],
            max: vec![2.0, 1.0],
        };
        let m = body_mass::<2>(&b, 3.0);
        assert_eq!(m.mass, 6.0);
        assert_eq!(m.centre, Vector::<2>::new(1.0, 0.5));
        assert!((m.inertia.moments.y - 2.5).abs() < 1e-12);
        assert_eq!(outline::<2>(&b).len(), 4);
    }
}
