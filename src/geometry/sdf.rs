//! Signed distance to analytic solids: negative inside the solid, positive in the fluid.
//! The gradient of the distance is the unit normal pointing into the fluid, so the closest
//! surface point of x is x − s(x) n̂(x); outside a box corner it is the corner itself, which
//! makes virtual markers of corner wall particles reflect through the corner (DESIGN §2).
//! Meshes answer the same question through [`MeshSolid`] (3D) and [`Section`] (2D).

use super::{MeshSolid, Section};
use crate::config::model::{Body, BodyCoupling, MeshGeometry, Solid};
use crate::particles::NO_SIDE;
use crate::Vector;
use std::sync::Arc;

#[derive(Debug, Clone, PartialEq)]
pub enum Shape<const D: usize> {
    /// Solid outside the interior box [lo, hi]; an infinite `hi` on an axis leaves that side open.
    Tank { lo: Vector<D>, hi: Vector<D> },
    /// Solid box [lo, hi].
    Box { lo: Vector<D>, hi: Vector<D> },
    /// Solid half-space {x : (x − point)·normal < 0}; `normal` is a unit vector into the fluid.
    Plane { point: Vector<D>, normal: Vector<D> },
    /// A closed triangle mesh (3D cases).
    Mesh(Arc<MeshSolid>),
    /// A mesh's cross-section at y = y₀ (2D cases, coordinates x, z).
    Section(Arc<Section>),
}

/// Faces of a box nearer than this (relative to the coordinates' size, metres) are equally
/// near: far above the round-off of x − lo (10⁻¹⁶ relative), far below any spacing.
const TIE: f64 = 1e-9;

/// Signed distance of x to the box [lo, hi] (negative inside) and its gradient.
fn box_distance<const D: usize>(x: &Vector<D>, lo: &Vector<D>, hi: &Vector<D>) -> (f64, Vector<D>) {
    // Per axis: q = distance outside the slab (negative inside), and the outward sign.
    let mut q = Vector::<D>::zeros();
    let mut sign = Vector::<D>::zeros();
    for k in 0..D {
        let below = lo[k] - x[k];
        let above = x[k] - hi[k];
        if above > below {
            q[k] = above;
            sign[k] = 1.0;
        } else {
            q[k] = below;
            sign[k] = -1.0;
        }
    }
    let outside = q.map(|v| v.max(0.0));
    let n_out = outside.norm();
    if n_out > 0.0 {
        let g = outside.component_mul(&sign) / n_out;
        (n_out, g)
    } else {
        // The nearest face; faces equally near (within round-off) go to the later axis, so
        // that a particle on a corner's diagonal takes the same face at every corner. Left
        // to round-off, the left corners of a box took its top and bottom and the right
        // corners its sides, and a floating box felt a torque from its first step
        // (0.36 N·m/m at d₀ = 0.01 under a weight of 392 N/m).
        let tie = TIE * x.amax().max(1.0);
        let (k, &m) = q
            .iter()
            .enumerate()
            .fold((0, &f64::NEG_INFINITY), |best, (k, v)| {
                if *v >= *best.1 - tie {
                    (k, v)
                } else {
                    best
                }
            });
        let mut g = Vector::<D>::zeros();
        g[k] = sign[k];
        (m, g)
    }
}

impl<const D: usize> Shape<D> {
    pub fn from_config(s: &Solid) -> Self {
        let v = |c: &[f64]| Vector::<D>::from_iterator(c.iter().copied());
        match s {
            Solid::Tank { min, max, open_top } => {
                let mut hi = v(max);
                if *open_top {
                    hi[D - 1] = f64::INFINITY;
                }
                Shape::Tank { lo: v(min), hi }
            }
            Solid::Box { min, max } => Shape::Box {
                lo: v(min),
                hi: v(max),
            },
            Solid::Plane { point, normal } => Shape::Plane {
                point: v(point),
                normal: v(normal).normalize(),
            },
            Solid::Mesh(wall) => Self::from_mesh(&wall.geometry),
        }
    }

    /// A mesh's shape: its section in 2D, the solid in 3D.
    pub fn from_mesh(mesh: &MeshGeometry) -> Self {
        match &mesh.section {
            Some(section) if D == 2 => Shape::Section(section.clone()),
            _ => Shape::Mesh(mesh.solid.clone()),
        }
    }

    /// The thinnest part of a mesh or section (a plate's thickness); None for analytic shapes.
    pub fn thinnest(&self) -> Option<f64> {
        match self {
            Shape::Mesh(mesh) => Some(mesh.thinnest()),
            Shape::Section(section) => Some(section.thinnest()),
            _ => None,
        }
    }

    /// (signed distance, unit normal into the fluid) at x.
    pub fn distance(&self, x: &Vector<D>) -> (f64, Vector<D>) {
        let (s, n, _) = self.distance_side(x);
        (s, n)
    }

    /// (signed distance, unit normal into the fluid, side tag) at x; the side tag is the
    /// closest mesh face or section segment, [`NO_SIDE`] for analytic solids.
    pub fn distance_side(&self, x: &Vector<D>) -> (f64, Vector<D>, u32) {
        let analytic = |(s, n): (f64, Vector<D>)| (s, n, NO_SIDE);
        match self {
            Shape::Tank { lo, hi } => {
                let (s, g) = box_distance(x, lo, hi);
                (-s, -g, NO_SIDE)
            }
            Shape::Box { lo, hi } => analytic(box_distance(x, lo, hi)),
            Shape::Plane { point, normal } => analytic(((x - point).dot(normal), *normal)),
            Shape::Mesh(mesh) => {
                let (s, n, face) = mesh.distance_face([x[0], x[1], x[2]]);
                (s, Vector::<D>::from_iterator(n), face as u32)
            }
            Shape::Section(section) => {
                let (s, n, segment) = section.distance_segment([x[0], x[1]]);
                (s, Vector::<D>::from_iterator(n), segment as u32)
            }
        }
    }
}

/// The union of a case's solids.
#[derive(Debug, Clone, Default)]
pub struct Solids<const D: usize> {
    pub shapes: Vec<Shape<D>>,
    /// Per shape: filled with wall particles (PMS bodies) rather than a shell.
    pub filled: Vec<bool>,
}

impl<const D: usize> Solids<D> {
    /// The case's walls; a mesh with `fill` and every PMS body are filled.
    pub fn from_config(walls: &[Solid], bodies: &[Option<Body>]) -> Self {
        let pms = |k: usize| {
            bodies
                .get(k)
                .and_then(Option::as_ref)
                .is_some_and(|b| b.coupling == BodyCoupling::Pms)
        };
        Solids {
            shapes: walls.iter().map(Shape::from_config).collect(),
            filled: walls
                .iter()
                .enumerate()
                .map(|(k, w)| matches!(w, Solid::Mesh(m) if m.fill) || pms(k))
                .collect(),
        }
    }

    /// Like [`Solids::distance`], with the side tag of the closest shape.
    pub fn distance_side(&self, x: &Vector<D>) -> Option<(f64, Vector<D>, usize, u32)> {
        self.shapes
            .iter()
            .enumerate()
            .map(|(k, s)| {
                let (d, n, side) = s.distance_side(x);
                (d, n, k, side)
            })
            .fold(None, |best, c| match best {
                Some(b) if b.0 <= c.0 => Some(b),
                _ => Some(c),
            })
    }

    /// Signed distance to the union (min over shapes), its normal, and the index of the shape.
    /// None when there are no solids.
    pub fn distance(&self, x: &Vector<D>) -> Option<(f64, Vector<D>, usize)> {
        self.distance_side(x).map(|(d, n, k, _)| (d, n, k))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    type V2 = Vector<2>;

    #[test]
    fn tank_wall_normals_point_into_the_fluid_and_corners_reflect_through_the_corner() {
        let t = Shape::Tank {
            lo: V2::new(0.0, 0.0),
            hi: V2::new(1.0, f64::INFINITY),
        };
        let (d, n) = t.distance(&V2::new(0.5, -0.1));
        assert!((d + 0.1).abs() < 1e-15 && (n - V2::new(0.0, 1.0)).norm() < 1e-15);
        let (d, n) = t.distance(&V2::new(1.2, 0.5));
        assert!((d + 0.2).abs() < 1e-15 && (n - V2::new(-1.0, 0.0)).norm() < 1e-15);
        // Corner: closest point is the corner (0, 0); marker x + 2|d| n is the point reflection.
        let x = V2::new(-0.03, -0.04);
        let (d, n) = t.distance(&x);
        assert!((d + 0.05).abs() < 1e-15);
        let marker = x + n * (2.0 * -d);
        assert!((marker - V2::new(0.03, 0.04)).norm() < 1e-15);
        // Inside the fluid the distance is positive, to the nearest wall.
        let (d, _) = t.distance(&V2::new(0.1, 5.0));
        assert!((d - 0.1).abs() < 1e-15);
    }

    #[test]
    fn box_and_plane_distances() {
        let b = Shape::Box {
            lo: V2::new(0.0, 0.0),
            hi: V2::new(1.0, 1.0),
        };
        let (d, n) = b.distance(&V2::new(0.5, 0.9));
        assert!((d + 0.1).abs() < 1e-15 && (n - V2::new(0.0, 1.0)).norm() < 1e-15);
        // On a corner's diagonal the vertical face wins at every corner, whatever the
        // round-off of the two distances.
        let b14 = Shape::Box {
            lo: V2::new(1.0, 0.35),
            hi: V2::new(1.4, 0.55),
        };
        for x in [
            V2::new(1.005, 0.355),
            V2::new(1.395, 0.355),
            V2::new(1.395, 0.545),
        ] {
            let (d, n) = b14.distance(&x);
            assert!((d + 0.005).abs() < 1e-12, "{d}");
            assert_eq!(n[0], 0.0, "{x:?} took a side: {n:?}");
        }
        let (d, n) = b.distance(&V2::new(0.5, -0.25));
        assert!((d - 0.25).abs() < 1e-15 && (n - V2::new(0.0, -1.0)).norm() < 1e-15);
        let p = Shape::Plane {
            point: V2::new(0.0, 0.0),
            normal: V2::new(-0.5, 3f64.sqrt() / 2.0),
        };
        let (d, _) = p.distance(&V2::new(1.0, 0.0));
        assert!((d + 0.5).abs() < 1e-15);
    }
}
