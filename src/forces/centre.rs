//! The point a solid's moment is taken about: the centroid of a box, mesh or 2D section
//! (its centre of mass at uniform density), the middle of a tank's interior, a plane's point.

use crate::config::model::Solid;
use crate::Vector;

pub fn centre<const D: usize>(solid: &Solid) -> Vector<D> {
    let v = |c: &[f64]| Vector::<D>::from_iterator(c.iter().copied());
    match solid {
        Solid::Tank { min, max, .. } | Solid::Box { min, max } => (v(min) + v(max)) * 0.5,
        Solid::Plane { point, .. } => v(point),
        Solid::Mesh(wall) => match &wall.geometry.section {
            Some(section) if D == 2 => v(&section.mass_properties(1.0).centre),
            _ => v(&wall.geometry.solid.mass_properties(1.0).centre),
        },
    }
}
