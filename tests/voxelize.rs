//! Voxelisation of meshes: particle volume, markers against an independent brute-force
//! point-to-mesh distance, face normals, file-format and unit invariance.

use std::path::Path;
use std::sync::Arc;
use washout::geometry::{generate, stl, stl::RawMesh, MeshSolid, Placement, Shape, Solids};
use washout::voxelize::{self, Lattice};
use washout::Vector;

type V3 = Vector<3>;

fn solid(mesh: RawMesh) -> MeshSolid {
    MeshSolid::from_mesh(mesh, Path::new("test.stl"), "m").expect("a valid mesh")
}

fn placed(mut mesh: RawMesh, placement: &Placement) -> MeshSolid {
    placement.apply(&mut mesh.vertices);
    solid(mesh)
}

/// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, §5.1.5),
/// written out independently of the library's parry-based query.
fn closest_on_triangle(p: V3, a: V3, b: V3, c: V3) -> V3 {
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(&ap), ac.dot(&ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return a;
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(&bp), ac.dot(&bp));
    if d3 >= 0.0 && d4 <= d3 {
        return b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return a + ab * (d1 / (d1 - d3));
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(&cp), ac.dot(&cp));
    if d6 >= 0.0 && d5 <= d6 {
        return c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return a + ac * (d2 / (d2 - d6));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    }
    let denom = 1.0 / (va + vb + vc);
    a + ab * (vb * denom) + ac * (vc * denom)
}

fn corners(mesh: &RawMesh, f: &[u32; 3]) -> [V3; 3] {
    f.map(|i| {
        let v = mesh.vertices[i as usize];
        V3::new(v[0], v[1], v[2])
    })
}

/// Unsigned distance from p to the mesh, and the closest face, by brute force.
fn brute_distance(mesh: &RawMesh, p: V3) -> (f64, usize) {
    mesh.faces
        .iter()
        .enumerate()
        .map(|(i, f)| {
            let [a, b, c] = corners(mesh, f);
            ((closest_on_triangle(p, a, b, c) - p).norm(), i)
        })
        .fold((f64::INFINITY, 0), |b, c| if c.0 < b.0 { c } else { b })
}

/// Inside by the parity of crossings of a ray in a generic direction (Möller–Trumbore).
fn brute_inside(mesh: &RawMesh, p: V3) -> bool {
    let dir = V3::new(0.5773, 0.3127, 0.7548).normalize();
    let mut crossings = 0;
    for f in &mesh.faces {
        let [a, b, c] = corners(mesh, f);
        let (e1, e2) = (b - a, c - a);
        let h = dir.cross(&e2);
        let det = e1.dot(&h);
        if det.abs() < 1e-14 {
            continue;
        }
        let s = p - a;
        let u = s.dot(&h) / det;
        let q = s.cross(&e1);
        let v = dir.dot(&q) / det;
        let t = e2.dot(&q) / det;
        if u >= 0.0 && v >= 0.0 && u + v <= 1.0 && t > 0.0 {
            crossings += 1;
        }
    }
    crossings % 2 == 1
}

/// The lattice over the box [lo, hi] padded by 3 d₀, with an origin not aligned with the mesh
/// (as a case's fluid region would give).
fn lattice_over(lo: [f64; 3], hi: [f64; 3], d0: f64) -> (Lattice<3>, V3, V3) {
    let lo = V3::from_iterator(lo.iter().map(|c| c - 3.0 * d0));
    let hi = V3::from_iterator(hi.iter().map(|c| c + 3.0 * d0));
    let origin = lo + V3::new(0.13, 0.29, 0.41) * d0;
    (Lattice { origin, d0 }, lo, hi)
}

fn lattice_for(solid: &MeshSolid, d0: f64) -> (Lattice<3>, V3, V3) {
    lattice_over(solid.lo, solid.hi, d0)
}

/// Filled voxel volume count·d₀³ against the mesh volume (divergence theorem).
fn volume_error(solid: MeshSolid, length: f64) -> f64 {
    let d0 = length / 40.0;
    let exact = solid.mass_properties(1.0).volume;
    let (lattice, lo, hi) = lattice_for(&solid, d0);
    let shape = Shape::<3>::Mesh(Arc::new(solid));
    let n = voxelize::filled(&shape, &lattice, &lo, &hi).len();
    (n as f64 * d0.powi(3) - exact).abs() / exact
}

fn rotated_box() -> MeshSolid {
    let placement = Placement {
        rotate_deg: [20.0, 35.0, 50.0],
        translate: [0.3, -0.2, 0.1],
        ..Default::default()
    };
    placed(generate::cuboid([0.0; 3], [1.0, 0.6, 0.4]), &placement)
}

fn sphere() -> MeshSolid {
    solid(generate::icosphere([0.1, 0.2, 0.3], 0.5, 4))
}

fn trapezoid() -> MeshSolid {
    solid(generate::girder_trapezoid_model())
}

// Tolerance 1 % (the issue's): the staircase error of a lattice count at L/d₀ = 40.
#[test]
fn filled_volume_within_one_percent_at_l_over_40() {
    for (name, s, length) in [
        ("rotated box", rotated_box(), 1.0),
        ("sphere", sphere(), 1.0),
        ("trapezoid", trapezoid(), 0.10),
    ] {
        let err = volume_error(s, length);
        println!("{name}: volume error {:.4} %", 100.0 * err);
        assert!(err < 0.01, "{name}: volume error {err}");
    }
}

fn shell(solid: MeshSolid, d0: f64) -> (washout::particles::WallSet<3>, RawMesh) {
    let (lo, hi) = (solid.lo, solid.hi);
    shell_over(solid, lo, hi, d0)
}

fn shell_over(
    solid: MeshSolid,
    lo: [f64; 3],
    hi: [f64; 3],
    d0: f64,
) -> (washout::particles::WallSet<3>, RawMesh) {
    let mesh = solid.mesh.clone();
    let (lattice, lo, hi) = lattice_over(lo, hi, d0);
    let solids = Solids {
        shapes: vec![Shape::Mesh(Arc::new(solid))],
        filled: vec![false],
    };
    (voxelize::walls(&solids, &lattice, &lo, &hi, 3.0 * d0), mesh)
}

// Tolerance 1e-9 relative to d₀: both distances are f64 computations on the same triangles.
#[test]
fn markers_lie_outside_at_the_wall_distance_and_face_normals_are_face_normals() {
    for (name, s, length) in [
        ("rotated box", rotated_box(), 1.0),
        ("sphere", sphere(), 1.0),
        ("trapezoid", trapezoid(), 0.10),
    ] {
        let d0 = length / 40.0;
        let (walls, mesh) = shell(s, d0);
        assert!(walls.len() > 100, "{name}: {} wall particles", walls.len());
        let mut face_particles = 0;
        for w in 0..walls.len() {
            let (x, m, d) = (walls.pos[w], walls.marker[w], walls.dist[w]);
            let (dw, _) = brute_distance(&mesh, x);
            assert!((dw - d).abs() < 1e-9 * d0, "{name}: wall {w} d {d} vs {dw}");
            assert!(brute_inside(&mesh, x), "{name}: wall {w} not inside");
            let (dm, face) = brute_distance(&mesh, m);
            assert!(
                (dm - d).abs() < 1e-9 * d0,
                "{name}: marker {w} at {dm}, d = {d}"
            );
            assert!(
                !brute_inside(&mesh, m) || d < 1e-12,
                "{name}: marker {w} inside"
            );
            // A particle whose closest point is well inside one face has that face's normal.
            let [a, b, c] = corners(&mesh, &mesh.faces[face]);
            let p = closest_on_triangle(x, a, b, c);
            let normal = (b - a).cross(&(c - a)).normalize();
            let area = (b - a).cross(&(c - a)).norm();
            let bary = [
                (b - p).cross(&(c - p)).norm(),
                (c - p).cross(&(a - p)).norm(),
                (a - p).cross(&(b - p)).norm(),
            ];
            if bary.iter().all(|&l| l > 1e-6 * area) {
                face_particles += 1;
                assert!(
                    (walls.normal[w] - normal).norm() < 1e-9,
                    "{name}: wall {w} normal"
                );
            }
        }
        println!(
            "{name}: {} wall particles, {face_particles} on faces",
            walls.len()
        );
        assert!(
            face_particles > walls.len() / 4,
            "{name}: too few face particles"
        );
    }
}

/// Shell particles over a fixed box around the model girders.
fn particles_of(solid: MeshSolid, d0: f64) -> Vec<(V3, V3, f64)> {
    let (walls, _) = shell_over(solid, [-0.06, -0.06, 0.0], [0.06, 0.06, 0.06], d0);
    (0..walls.len())
        .map(|w| (walls.pos[w], walls.normal[w], walls.dist[w]))
        .collect()
}

#[test]
fn ascii_and_binary_stl_of_the_same_mesh_give_identical_particles() {
    let mesh = generate::girder_trapezoid_model();
    let ascii = stl::parse(&stl::to_ascii(&mesh, "t")).expect("ASCII STL");
    let binary = stl::parse(&stl::to_binary(&mesh)).expect("binary STL");
    assert_eq!(ascii, binary);
    let d0 = 0.10 / 40.0;
    assert_eq!(
        particles_of(solid(ascii), d0),
        particles_of(solid(binary), d0)
    );
}

// Positions must match exactly; distances to 1e-6 d₀ because the file stores f32: 0.05 m and
// 50 mm round differently (relative 6e-8).
#[test]
fn a_mesh_in_mm_with_units_mm_gives_the_particles_of_the_mesh_in_m() {
    let metres = generate::girder_trapezoid_model();
    let mut millimetres = metres.clone();
    for v in &mut millimetres.vertices {
        *v = v.map(|c| c * 1000.0);
    }
    let read = |m: &RawMesh, units| {
        let mut raw = stl::parse(&stl::to_binary(m)).expect("binary STL");
        Placement {
            units,
            ..Default::default()
        }
        .apply(&mut raw.vertices);
        solid(raw)
    };
    let d0 = 0.10 / 40.0;
    let a = particles_of(read(&metres, washout::geometry::Units::Metre), d0);
    let b = particles_of(read(&millimetres, washout::geometry::Units::Millimetre), d0);
    assert_eq!(a.len(), b.len());
    for (p, q) in a.iter().zip(&b) {
        assert_eq!(p.0, q.0);
        assert!((p.1 - q.1).norm() < 1e-6 && (p.2 - q.2).abs() < 1e-6 * d0);
    }
}
