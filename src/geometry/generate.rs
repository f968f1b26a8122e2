//! Closed, outward-oriented triangle meshes made by program: prisms (a simple polygon in x–z
//! extruded along y), boxes, icospheres, and the girders of `geometry/` (see its README for the
//! dimensions and their source). Used by `examples/make_geometry.rs` and the tests.

use super::mass::signed_volume;
use super::stl::RawMesh;

fn cross(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

fn inside_triangle(p: [f64; 2], a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> bool {
    cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0
}

/// Ear-clipping triangulation of a simple counter-clockwise polygon without collinear
/// consecutive vertices (Meisters 1975); O(n³), for the few dozen vertices of a section.
fn ear_clip(poly: &[[f64; 2]]) -> Vec<[u32; 3]> {
    let mut left: Vec<usize> = (0..poly.len()).collect();
    let mut out = Vec::new();
    while left.len() > 3 {
        let n = left.len();
        let ear = (0..n).find(|&i| {
            let (a, b, c) = (left[(i + n - 1) % n], left[i], left[(i + 1) % n]);
            cross(poly[a], poly[b], poly[c]) > 0.0
                && left
                    .iter()
                    .filter(|&&k| k != a && k != b && k != c)
                    .all(|&k| !inside_triangle(poly[k], poly[a], poly[b], poly[c]))
        });
        let Some(i) = ear else { break };
        out.push([left[(i + n - 1) % n], left[i], left[(i + 1) % n]].map(|k| k as u32));
        left.remove(i);
    }
    if left.len() == 3 {
        out.push([left[0], left[1], left[2]].map(|k| k as u32));
    }
    out
}

/// Flips every face when the signed volume is negative.
fn outward(mut mesh: RawMesh) -> RawMesh {
    if signed_volume(&mesh) < 0.0 {
        for f in &mut mesh.faces {
            f.swap(1, 2);
        }
    }
    mesh
}

/// The simple polygon `section` (x, z) extruded along y from y0 to y1.
pub fn prism(section: &[[f64; 2]], y0: f64, y1: f64) -> RawMesh {
    let area: f64 = (0..section.len())
        .map(|i| cross([0.0; 2], section[i], section[(i + 1) % section.len()]))
        .sum();
    let poly: Vec<[f64; 2]> = if area < 0.0 {
        section.iter().rev().copied().collect()
    } else {
        section.to_vec()
    };
    let n = poly.len() as u32;
    let mut mesh = RawMesh::default();
    for y in [y0, y1] {
        mesh.vertices.extend(poly.iter().map(|p| [p[0], y, p[1]]));
    }
    for i in 0..n {
        let j = (i + 1) % n;
        mesh.faces.push([i, j, n + j]);
        mesh.faces.push([i, n + j, n + i]);
    }
    for [a, b, c] in ear_clip(&poly) {
        mesh.faces.push([a, c, b]);
        mesh.faces.push([n + a, n + b, n + c]);
    }
    outward(mesh)
}

/// A circular cylinder of `radius` about the y axis through the origin, from y0 to y1: the
/// prism of a regular polygon of `sides` vertices on the circle (its area is the circle's to
/// 1 − sin(2π/n) n/(2π), 0.07 % at n = 96).
pub fn cylinder(radius: f64, sides: usize, y0: f64, y1: f64) -> RawMesh {
    let section: Vec<[f64; 2]> = (0..sides)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / sides as f64;
            [radius * a.cos(), radius * a.sin()]
        })
        .collect();
    prism(&section, y0, y1)
}

/// The box [lo, hi].
pub fn cuboid(lo: [f64; 3], hi: [f64; 3]) -> RawMesh {
    prism(
        &[
            [lo[0], lo[2]],
            [hi[0], lo[2]],
            [hi[0], hi[2]],
            [lo[0], hi[2]],
        ],
        lo[1],
        hi[1],
    )
}

/// A sphere as a subdivided icosahedron (20·4^levels faces), vertices on the sphere.
pub fn icosphere(centre: [f64; 3], radius: f64, levels: u32) -> RawMesh {
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let mut v: Vec<[f64; 3]> = vec![
        [-1.0, t, 0.0],
        [1.0, t, 0.0],
        [-1.0, -t, 0.0],
        [1.0, -t, 0.0],
        [0.0, -1.0, t],
        [0.0, 1.0, t],
        [0.0, -1.0, -t],
        [0.0, 1.0, -t],
        [t, 0.0, -1.0],
        [t, 0.0, 1.0],
        [-t, 0.0, -1.0],
        [-t, 0.0, 1.0],
    ];
    let mut faces: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    let unit = |p: [f64; 3]| {
        let l = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
        p.map(|c| c / l)
    };
    v = v.into_iter().map(unit).collect();
    for _ in 0..levels {
        let mut mid = std::collections::HashMap::new();
        let mut split = |a: u32, b: u32, v: &mut Vec<[f64; 3]>| {
            *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
                let (p, q) = (v[a as usize], v[b as usize]);
                v.push(unit([
                    (p[0] + q[0]) / 2.0,
                    (p[1] + q[1]) / 2.0,
                    (p[2] + q[2]) / 2.0,
                ]));
                v.len() as u32 - 1
            })
        };
        let mut next = Vec::with_capacity(faces.len() * 4);
        for [a, b, c] in faces {
            let (ab, bc, ca) = (
                split(a, b, &mut v),
                split(b, c, &mut v),
                split(c, a, &mut v),
            );
            next.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        faces = next;
    }
    let vertices = v
        .iter()
        .map(|p| std::array::from_fn(|k| centre[k] + radius * p[k]))
        .collect();
    outward(RawMesh { vertices, faces })
}

/// Flume-scale rectangular model girder: 0.10 m wide (x) × 0.05 m high (z), 0.10 m deep (y).
pub const RECT_MODEL: (f64, f64, f64) = (0.10, 0.05, 0.10);
/// Flume-scale upside-down trapezoid: top 0.10 m, bottom 0.06 m, 0.05 m high, 0.10 m deep.
pub const TRAPEZOID_MODEL: (f64, f64, f64, f64) = (0.10, 0.06, 0.05, 0.10);
/// Real-size segment depth along the span [m] (paper §5.2).
pub const REAL_DEPTH: f64 = 12.2;

pub fn girder_rect_model() -> RawMesh {
    let (w, h, depth) = RECT_MODEL;
    cuboid([-w / 2.0, -depth / 2.0, 0.0], [w / 2.0, depth / 2.0, h])
}

pub fn girder_trapezoid_model() -> RawMesh {
    let (top, bottom, h, depth) = TRAPEZOID_MODEL;
    let section = [
        [-bottom / 2.0, 0.0],
        [bottom / 2.0, 0.0],
        [top / 2.0, h],
        [-top / 2.0, h],
    ];
    prism(&section, -depth / 2.0, depth / 2.0)
}

/// Cross-section (x, z) of the real-size segment: a 8.6 m × 0.22 m deck slab on four PC
/// I-girders at 2.1 m spacing (web 0.20 m, bottom flange 0.50 m × 0.25 m), 1.60 m overall.
pub fn girder_real_section() -> Vec<[f64; 2]> {
    let (width, slab, height) = (8.6, 0.22, 1.60);
    let (web, flange_w, flange_h) = (0.20, 0.50, 0.25);
    let under = height - slab;
    let mut s = vec![
        [width / 2.0, height],
        [-width / 2.0, height],
        [-width / 2.0, under],
    ];
    for c in [-3.15, -1.05, 1.05, 3.15] {
        s.extend([
            [c - web / 2.0, under],
            [c - web / 2.0, flange_h],
            [c - flange_w / 2.0, flange_h],
            [c - flange_w / 2.0, 0.0],
            [c + flange_w / 2.0, 0.0],
            [c + flange_w / 2.0, flange_h],
            [c + web / 2.0, flange_h],
            [c + web / 2.0, under],
        ]);
    }
    s.push([width / 2.0, under]);
    s
}

pub fn girder_real_segment() -> RawMesh {
    prism(&girder_real_section(), -REAL_DEPTH / 2.0, REAL_DEPTH / 2.0)
}
