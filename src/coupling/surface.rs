//! The surface of a moving body for ParaView (`<body>.pvd`, one `.vtp` per frame): the solid's
//! triangles in the body frame, placed at the body's pose each frame. A 3D box is its 12
//! triangles, a mesh its own; a 2D body (box or section) is its outline extruded into a ribbon
//! d₀ wide across y, so that ParaView draws it in the x–z plane with the particles.

use super::mass::outline;
use crate::config::model::Solid;
use crate::geometry::stl::RawMesh;
use crate::rigid::Placement;
use crate::Vector;

/// The outline's closed polygon in 2D (box corners in order, or the section's segments).
fn outline_2d(solid: &Solid) -> Vec<([f64; 2], [f64; 2])> {
    match solid {
        Solid::Box { min, max } => {
            let c = [
                [min[0], min[1]],
                [max[0], min[1]],
                [max[0], max[1]],
                [min[0], max[1]],
            ];
            (0..4).map(|k| (c[k], c[(k + 1) % 4])).collect()
        }
        Solid::Mesh(wall) => match &wall.geometry.section {
            Some(section) => section.segments.iter().map(|s| (s.a, s.b)).collect(),
            None => Vec::new(),
        },
        Solid::Tank { .. } | Solid::Plane { .. } => Vec::new(),
    }
}

/// A 2D solid's outline (x–z) extruded across y ± `half`, relative to the point `x0`: its side
/// band, two triangles per outline segment.
pub fn band<const D: usize>(solid: &Solid, x0: &Vector<D>, half: f64) -> RawMesh {
    let mut mesh = RawMesh {
        vertices: Vec::new(),
        faces: Vec::new(),
    };
    for (a, b) in outline_2d(solid) {
        let k = mesh.vertices.len() as u32;
        for (p, y) in [(a, -half), (b, -half), (b, half), (a, half)] {
            mesh.vertices.push([p[0] - x0[0], y, p[1] - x0[1]]);
        }
        mesh.faces.push([k, k + 1, k + 2]);
        mesh.faces.push([k, k + 2, k + 3]);
    }
    mesh
}

/// The body-frame surface of `solid` (offsets from the centre of mass `x0`).
pub fn body_surface<const D: usize>(solid: &Solid, x0: &Vector<D>, d0: f64) -> RawMesh {
    let mut mesh = RawMesh {
        vertices: Vec::new(),
        faces: Vec::new(),
    };
    if D == 2 {
        return band(solid, x0, 0.5 * d0);
    }
    // The outline's vertices (box corners with bit k set at max along axis k, or the mesh's).
    mesh.vertices = outline::<D>(solid)
        .iter()
        .map(|v| [v[0] - x0[0], v[1] - x0[1], v[2] - x0[2]])
        .collect();
    mesh.faces = match solid {
        // Outward-wound faces of the box, as quads of corner indices.
        Solid::Box { .. } => [
            [0, 2, 3, 1],
            [4, 5, 7, 6],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 4, 6, 2],
            [1, 3, 7, 5],
        ]
        .iter()
        .flat_map(|q: &[u32; 4]| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
        .collect(),
        Solid::Mesh(wall) => wall.geometry.solid.mesh.faces.clone(),
        Solid::Tank { .. } | Solid::Plane { .. } => Vec::new(),
    };
    mesh
}

/// The surface at the pose `pose` (2D: the x–z part turns, y stays).
pub fn placed<const D: usize>(surface: &RawMesh, pose: &Placement<D>) -> RawMesh {
    let vertices = surface
        .vertices
        .iter()
        .map(|v| {
            let r = match D {
                2 => Vector::<D>::from_fn(|k, _| v[2 * k]),
                _ => Vector::<D>::from_fn(|k, _| v[k]),
            };
            let x = pose.world_point(&r);
            match D {
                2 => [x[0], v[1], x[1]],
                _ => [x[0], x[1], x[2]],
            }
        })
        .collect();
    RawMesh {
        vertices,
        faces: surface.faces.clone(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rigid::{Inertia, RigidBody};
    use nalgebra::{UnitQuaternion, Vector3};

    /// The 3D box surface is closed and outward (its signed volume is the box's), and a 2D
    /// box's ribbon, turned a quarter turn about y, swaps its x and z extents.
    #[test]
    fn box_surfaces_are_closed_and_follow_the_pose() {
        let b3 = Solid::Box {
            min: vec![0.0, 0.0, 0.0],
            max: vec![2.0, 1.0, 0.5],
        };
        let m = body_surface::<3>(&b3, &Vector::<3>::new(1.0, 0.5, 0.25), 0.1);
        let v = crate::geometry::mass::signed_volume(&m);
        assert!((v - 1.0).abs() < 1e-12, "{v}");
        let b2 = Solid::Box {
            min: vec![0.0, 0.0],
            max: vec![0.4, 0.2],
        };
        let x0 = Vector::<2>::new(0.2, 0.1);
        let s = body_surface::<2>(&b2, &x0, 0.01);
        let mut body = RigidBody::new(1.0, Inertia::planar(1.0), Vector::<2>::new(1.0, 1.0));
        body.orientation =
            UnitQuaternion::from_axis_angle(&Vector3::y_axis(), std::f64::consts::FRAC_PI_2);
        let p = placed(&s, &Placement::of(&body));
        let span = |k: usize| {
            let (lo, hi) = p
                .vertices
                .iter()
                .fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(v[k]), b.max(v[k])));
            hi - lo
        };
        assert!((span(0) - 0.2).abs() < 1e-12 && (span(2) - 0.4).abs() < 1e-12);
        assert!((span(1) - 0.01).abs() < 1e-12);
    }
}
