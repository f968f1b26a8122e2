//! Ghost wall particles behind thin plates (DESIGN §2, "thin parts"): across a web or slab
//! thinner than the kernel support the shell holds fewer layers than the support needs, and
//! the water on one face saw a kernel with a hole where the solid's depth should be. At
//! d₀ = 0.2 the real girder's 0.20 m webs are one particle thick: submerged in still water,
//! its load came out downward (−46 kN/m against a buoyancy of +32 kN/m) and the water blew up
//! within 0.3 s, fixed or on bearings.
//!
//! The ghosts complete the shell of each face F of a thin part: every lattice point x outside
//! the solids that lies behind F's plane by 0 < δ < support, with its foot x + δ n̂_F on F,
//! becomes a wall particle of F's side with normal n̂_F, distance δ and marker x + 2δ n̂_F (in
//! F's water, paper §3.1); so does a point of the shell whose own particle serves a face
//! facing the other way (a web one particle thick serves one face, the ghost there the
//! other). Such a point lies in the water of the plate's other face or in its shell; the
//! neighbour rule (isph::neighborhood) pairs a ghost only with water in front of its face,
//! so the two waters never see each other's ghosts. The path from x to its foot crosses the
//! solid (just behind F is inside it, x is outside), so the solid there is thinner than δ:
//! ghosts only arise at thin parts.

use crate::geometry::{MeshSolid, Section, Shape};
use crate::Vector;

/// Round-off allowance on a face's extent and on the plane test, relative to the spacing.
const TOLERANCE: f64 = 1e-9;

/// One ghost of lattice point x: the face's outward normal, the depth δ behind it, the face,
/// and the extent of the flat face around the ghost's foot: how far it reaches along −u, +u
/// (and −v, +v in 3D, v = n̂ × u) from the foot, u a unit tangent (`tangent`). Water in
/// front of the face's plane but beyond its extent sees the face's plate from the side or
/// through another part of the solid (above a deck, the ghosts of the web beneath it).
pub(super) struct Ghost<const D: usize> {
    pub normal: Vector<D>,
    pub depth: f64,
    pub face: u32,
    pub tangent: Vector<D>,
    pub reach: [f64; 4],
    /// Where the plate ends behind the face, along n̂ from the ghost (δ − the plate's
    /// thickness at the foot): water below that is beyond the plate.
    pub far: f64,
}

/// The ghosts of x behind the faces of `shape` (a mesh or section; analytic solids have no
/// thin parts), one per distinct face plane (a flat face cut into several triangles or
/// segments claims x once).
pub(super) fn ghosts_of<const D: usize>(
    shape: &Shape<D>,
    x: &Vector<D>,
    support: f64,
    d0: f64,
) -> Vec<Ghost<D>> {
    let eps = TOLERANCE * d0;
    let mut out: Vec<Ghost<D>> = Vec::new();
    let mut claim = |normal: Vector<D>, depth: f64, face: u32| {
        let seen = out
            .iter()
            .any(|g| (g.depth - depth).abs() < eps && (g.normal - normal).norm() < TOLERANCE);
        if depth > eps && depth < support && !seen {
            let tangent = tangent_of(&normal);
            out.push(Ghost {
                normal,
                depth,
                face,
                tangent,
                reach: [0.0; 4],
                far: 0.0,
            });
        }
    };
    faces_over(shape, x, eps, &mut claim);
    for g in &mut out {
        let foot = x + g.normal * g.depth;
        let offset = foot.dot(&g.normal);
        let on = |q: &Vector<D>| on_flat_face(shape, q, &g.normal, offset, eps);
        let dirs = [-g.tangent, g.tangent];
        let bi = bitangent(&g.normal, &g.tangent);
        for (k, dir) in dirs
            .into_iter()
            .chain(bi.into_iter().flat_map(|v| [-v, v]))
            .enumerate()
        {
            g.reach[k] = extent(&foot, &dir, 2.0 * support, 0.25 * d0, &on);
        }
        let solid = |q: &Vector<D>| shape.distance(q).0 < 0.0;
        let start = foot - g.normal * eps;
        g.far = g.depth - eps - extent(&start, &-g.normal, 2.0 * support, 0.25 * d0, &solid);
    }
    // A foot on the face's edge (a lattice point on the plane of a deck's end) is beside the
    // plate as much as behind it: water there is neither given that ghost nor hidden by it.
    let dims = 2 * (D - 1);
    out.retain(|g| g.reach[..dims].iter().all(|&e| e > 2.0 * eps));
    out
}

/// A unit tangent of a face with normal n̂: in 2D n̂ turned by 90°; in 3D n̂ × e, e the
/// coordinate axis least aligned with n̂ (the first of equals).
fn tangent_of<const D: usize>(n: &Vector<D>) -> Vector<D> {
    if D == 2 {
        return Vector::<D>::from_fn(|k, _| if k == 0 { -n[1] } else { n[0] });
    }
    let k = (0..D).fold(0, |b, k| if n[k].abs() < n[b].abs() { k } else { b });
    let mut e = Vector::<D>::zeros();
    e[k] = 1.0;
    cross(n, &e).normalize()
}

/// v = n̂ × u in 3D; none in 2D.
pub(crate) fn bitangent<const D: usize>(n: &Vector<D>, u: &Vector<D>) -> Option<Vector<D>> {
    (D == 3).then(|| cross(n, u))
}

fn cross<const D: usize>(a: &Vector<D>, b: &Vector<D>) -> Vector<D> {
    Vector::<D>::from_fn(|k, _| {
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        a[i] * b[j] - a[j] * b[i]
    })
}

/// How far the flat face `on` holds from `foot` along `dir`, up to `cap`: marched in `step`s,
/// then the edge bisected to round-off.
fn extent<const D: usize>(
    foot: &Vector<D>,
    dir: &Vector<D>,
    cap: f64,
    step: f64,
    on: &impl Fn(&Vector<D>) -> bool,
) -> f64 {
    let mut inside = 0.0;
    while inside < cap {
        let next = (inside + step).min(cap);
        if !on(&(foot + dir * next)) {
            let mut outside = next;
            for _ in 0..40 {
                let mid = 0.5 * (inside + outside);
                if on(&(foot + dir * mid)) {
                    inside = mid;
                } else {
                    outside = mid;
                }
            }
            return inside;
        }
        inside = next;
    }
    cap
}

/// Whether q lies on a face of `shape` with outward normal n̂ in the plane x·n̂ = offset.
fn on_flat_face<const D: usize>(
    shape: &Shape<D>,
    q: &Vector<D>,
    n: &Vector<D>,
    offset: f64,
    eps: f64,
) -> bool {
    let mut found = false;
    let mut check = |normal: Vector<D>, depth: f64, _face: u32| {
        found |= (normal - n).norm() < TOLERANCE && depth.abs() < eps;
    };
    if (q.dot(n) - offset).abs() >= eps {
        return false;
    }
    faces_over(shape, q, eps, &mut check);
    found
}

/// Calls f(outward normal, depth of x behind the face's plane, face) for every face of a mesh
/// or section whose plane x's foot falls on (analytic solids have none).
fn faces_over<const D: usize>(
    shape: &Shape<D>,
    x: &Vector<D>,
    eps: f64,
    f: &mut impl FnMut(Vector<D>, f64, u32),
) {
    let v = |n: &[f64]| Vector::<D>::from_iterator(n.iter().copied());
    match shape {
        Shape::Section(s) => section_faces(s, [x[0], x[1]], eps, |n, d, k| f(v(&n), d, k)),
        Shape::Mesh(m) => mesh_faces(m, [x[0], x[1], x[2]], eps, |n, d, k| f(v(&n), d, k)),
        _ => {}
    }
}

/// Segments with x's foot on them (their line ahead of x along the normal when the depth
/// is positive).
fn section_faces(section: &Section, x: [f64; 2], eps: f64, mut f: impl FnMut([f64; 2], f64, u32)) {
    for (i, s) in section.segments.iter().enumerate() {
        let n = s.normal;
        let depth = (s.a[0] - x[0]) * n[0] + (s.a[1] - x[1]) * n[1];
        let foot = [x[0] + depth * n[0], x[1] + depth * n[1]];
        let d = [s.b[0] - s.a[0], s.b[1] - s.a[1]];
        let len2 = d[0] * d[0] + d[1] * d[1];
        let t = ((foot[0] - s.a[0]) * d[0] + (foot[1] - s.a[1]) * d[1]) / len2;
        let slack = eps / len2.sqrt();
        if t > -slack && t < 1.0 + slack {
            f(n, depth, i as u32);
        }
    }
}

/// Triangles with x's foot inside them (barycentric coordinates, Ericson, Real-Time
/// Collision Detection, §3.4).
fn mesh_faces(mesh: &MeshSolid, x: [f64; 3], eps: f64, mut f: impl FnMut([f64; 3], f64, u32)) {
    for (fi, face) in mesh.mesh.faces.iter().enumerate() {
        let a = mesh.mesh.vertices[face[0] as usize];
        let n = mesh.face_normal(fi);
        let depth = (0..3).map(|k| (a[k] - x[k]) * n[k]).sum::<f64>();
        let foot = [0, 1, 2].map(|k| x[k] + depth * n[k]);
        let bary = mesh.barycentric(fi, foot);
        if bary.denom <= 0.0 {
            continue;
        }
        let [_, l1, l2] = bary.lambda;
        let slack = eps / bary.longest_edge;
        if l1 > -slack && l2 > -slack && l1 + l2 < 1.0 + slack {
            f(n, depth, fi as u32);
        }
    }
}

/// The lattice box a shape's ghosts can lie in: its bounds grown by the support.
pub(super) fn reach<const D: usize>(
    shape: &Shape<D>,
    support: f64,
) -> Option<(Vector<D>, Vector<D>)> {
    let (lo, hi) = match shape {
        Shape::Section(s) => {
            let pts = s.segments.iter().flat_map(|g| [g.a, g.b]);
            let lo = pts
                .clone()
                .fold([f64::MAX; 2], |m, p| [m[0].min(p[0]), m[1].min(p[1])]);
            let hi = pts.fold([f64::MIN; 2], |m, p| [m[0].max(p[0]), m[1].max(p[1])]);
            (lo.to_vec(), hi.to_vec())
        }
        Shape::Mesh(m) => (m.lo.to_vec(), m.hi.to_vec()),
        _ => return None,
    };
    Some((
        Vector::<D>::from_fn(|k, _| lo[k] - support),
        Vector::<D>::from_fn(|k, _| hi[k] + support),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Segment;
    use std::sync::Arc;

    /// A plate 0.2 thick (z in [0, 0.2]), 2 long, as a closed section.
    fn plate() -> Shape<2> {
        let seg = |a: [f64; 2], b: [f64; 2], normal: [f64; 2]| Segment { a, b, normal };
        Shape::Section(Arc::new(Section {
            y: 0.0,
            segments: vec![
                seg([0.0, 0.0], [2.0, 0.0], [0.0, -1.0]),
                seg([2.0, 0.0], [2.0, 0.2], [1.0, 0.0]),
                seg([2.0, 0.2], [0.0, 0.2], [0.0, 1.0]),
                seg([0.0, 0.2], [0.0, 0.0], [-1.0, 0.0]),
            ],
        }))
    }

    #[test]
    fn a_point_under_a_plate_is_a_ghost_of_its_top_face_only() {
        let g = ghosts_of(&plate(), &Vector::<2>::new(1.5, -0.1), 0.6, 0.2);
        assert_eq!(g.len(), 1);
        assert_eq!(g[0].normal, Vector::<2>::new(0.0, 1.0));
        assert!((g[0].depth - 0.3).abs() < 1e-12);
        assert_eq!(g[0].face, 2);
        // The top face runs from x = 0 to 2; the tangent is the normal turned by 90°, −x.
        assert_eq!(g[0].tangent, Vector::<2>::new(-1.0, 0.0));
        assert!((g[0].reach[0] - 0.5).abs() < 1e-9, "{:?}", g[0].reach);
        assert!(
            (g[0].reach[1] - 1.2).abs() < 1e-9,
            "capped at twice the support"
        );
        // The plate's bottom is 0.1 above the point: water below z = 0 is beyond the plate.
        assert!((g[0].far - 0.1).abs() < 1e-9, "far {}", g[0].far);
        // Under the plate's end the foot is on the edge: no ghost.
        assert!(ghosts_of(&plate(), &Vector::<2>::new(2.0, -0.1), 0.6, 0.2).is_empty());
    }

    #[test]
    fn beyond_the_support_or_past_the_plate_end_no_ghost() {
        // 0.5 under the bottom: 0.7 behind the top, more than the support.
        assert!(ghosts_of(&plate(), &Vector::<2>::new(1.0, -0.5), 0.6, 0.2).is_empty());
        // Beside the plate's end, under its bottom plane: the foot on the top plane is off
        // the plate.
        assert!(ghosts_of(&plate(), &Vector::<2>::new(2.1, -0.1), 0.6, 0.2).is_empty());
    }

    #[test]
    fn the_reach_is_the_bounds_grown_by_the_support() {
        let (lo, hi) = reach(&plate(), 0.6).unwrap();
        assert!((lo - Vector::<2>::new(-0.6, -0.6)).norm() < 1e-12);
        assert!((hi - Vector::<2>::new(2.6, 0.8)).norm() < 1e-12);
    }
}
