//! Area-weighted sample points on a solid's surface, for the surface integral of the pressure
//! (DESIGN §2, the cross-check of the pair forces): a 2D section's segments cut into pieces,
//! a 3D mesh's triangles subdivided, each sample at the piece's centroid with its length (2D,
//! per unit depth) or area and the outward normal. Midpoint and centroid rules integrate a
//! linear pressure exactly over each piece, so hydrostatics is integrated without error.

use super::mesh::MeshSolid;
use super::sdf::Shape;
use super::section::Section;
use crate::Vector;

#[derive(Debug, Clone, PartialEq)]
pub struct SurfaceSample<const D: usize> {
    pub x: Vector<D>,
    /// Outward unit normal of the solid (into the fluid).
    pub normal: Vector<D>,
    /// Length (2D, per unit depth) or area (3D) the sample stands for.
    pub area: f64,
}

/// Samples at most `spacing` apart on a mesh or section; `None` for analytic shapes, whose
/// faces are integrated on the wall lattice instead.
pub fn samples<const D: usize>(shape: &Shape<D>, spacing: f64) -> Option<Vec<SurfaceSample<D>>> {
    match shape {
        Shape::Section(section) => Some(section_samples(section, spacing)),
        Shape::Mesh(mesh) => Some(mesh_samples(mesh, spacing)),
        _ => None,
    }
}

fn vector<const D: usize>(c: &[f64]) -> Vector<D> {
    Vector::<D>::from_iterator(c.iter().copied())
}

fn section_samples<const D: usize>(section: &Section, spacing: f64) -> Vec<SurfaceSample<D>> {
    let mut out = Vec::new();
    for s in &section.segments {
        let (a, b) = (vector::<D>(&s.a), vector::<D>(&s.b));
        let len = (b - a).norm();
        let n = (len / spacing).ceil().max(1.0) as usize;
        for i in 0..n {
            let t = (i as f64 + 0.5) / n as f64;
            out.push(SurfaceSample {
                x: a + (b - a) * t,
                normal: vector(&s.normal),
                area: len / n as f64,
            });
        }
    }
    out
}

/// Each triangle bisected at the midpoint of its longest edge until no edge is longer than
/// `spacing`, sampled at the pieces' centroids. The piece count follows the area (and the
/// perimeter) rather than the longest edge squared: n² congruent pieces with n set by the
/// longest edge put 10⁵ samples on each of the long, thin triangles of an extruded girder
/// (12.2 m by 0.2 m), and `check` of the real girder ran out of 24 GB.
fn mesh_samples<const D: usize>(mesh: &MeshSolid, spacing: f64) -> Vec<SurfaceSample<D>> {
    let m = &mesh.mesh;
    let mut out = Vec::new();
    let mut stack = Vec::new();
    for (k, f) in m.faces.iter().enumerate() {
        let normal = vector::<D>(&mesh.face_normal(k));
        stack.push(f.map(|i| vector::<D>(&m.vertices[i as usize])));
        while let Some([a, b, c]) = stack.pop() {
            let edges = [(b - a).norm(), (c - b).norm(), (a - c).norm()];
            let (longest, at) =
                edges.iter().enumerate().fold(
                    (0.0, 0),
                    |(l, k), (j, &e)| if e > l { (e, j) } else { (l, k) },
                );
            if longest <= spacing {
                let area = 0.5 * (b - a).cross(&(c - a)).norm();
                out.push(SurfaceSample {
                    x: (a + b + c) / 3.0,
                    normal,
                    area,
                });
                continue;
            }
            // Split the longest edge (a–b, b–c or c–a) at its midpoint; both halves keep the
            // winding.
            let [p, q, r] = match at {
                0 => [a, b, c],
                1 => [b, c, a],
                _ => [c, a, b],
            };
            let mid = (p + q) * 0.5;
            stack.push([p, mid, r]);
            stack.push([mid, q, r]);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::generate;
    use std::path::Path;
    use std::sync::Arc;

    fn cube() -> Arc<MeshSolid> {
        let raw = generate::cuboid([0.0, 0.0, 0.0], [1.0, 2.0, 0.5]);
        Arc::new(MeshSolid::from_mesh(raw, Path::new("cube.stl"), "m").unwrap())
    }

    #[test]
    fn mesh_samples_integrate_area_and_closed_surface_to_zero() {
        let solid = cube();
        let s = samples::<3>(&Shape::Mesh(solid), 0.1).unwrap();
        let area: f64 = s.iter().map(|s| s.area).sum();
        assert!((area - 2.0 * (2.0 + 0.5 + 1.0)).abs() < 1e-12, "{area}");
        // ∮ n dA = 0 and ∮ z n dA = V e_z (divergence theorem): exact for the centroid rule.
        let flux = s
            .iter()
            .fold(Vector::<3>::zeros(), |f, s| f + s.normal * s.area);
        let moment = s.iter().fold(Vector::<3>::zeros(), |f, s| {
            f + s.normal * (s.area * s.x[2])
        });
        assert!(flux.norm() < 1e-12, "{flux}");
        assert!(
            (moment - Vector::<3>::new(0.0, 0.0, 1.0)).norm() < 1e-12,
            "{moment}"
        );
        assert!(s.iter().all(|s| s.area <= 0.5 * 0.1 * 0.1 + 1e-15));
    }

    #[test]
    fn section_samples_integrate_a_linear_pressure_exactly() {
        let solid = cube();
        let section = Section::slice(&solid, 1.0).unwrap();
        let s = samples::<2>(&Shape::Section(Arc::new(section)), 0.07).unwrap();
        let perimeter: f64 = s.iter().map(|s| s.area).sum();
        assert!((perimeter - 3.0).abs() < 1e-12, "{perimeter}");
        // −∮ p n ds with p = 1 − z: the buoyancy of the 1 × 0.5 section, +0.5 along z.
        let f = s.iter().fold(Vector::<2>::zeros(), |f, s| {
            f - s.normal * ((1.0 - s.x[1]) * s.area)
        });
        assert!((f - Vector::<2>::new(0.0, 0.5)).norm() < 1e-12, "{f}");
    }
}
