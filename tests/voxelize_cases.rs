//! Mesh walls through the case file: 2D sections and 3D meshes in a scene, the real-size
//! girder's mass properties against a fine particle sum, and reflection of markers through
//! re-entrant edges.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use washout::config::load_case;
use washout::config::model::Solid;
use washout::geometry::{generate, mass, MeshSolid, Placement, Shape};
use washout::particles::NO_SIDE;
use washout::voxelize::{self, Lattice};
use washout::{scenario, Vector};

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/config/good")
        .join(name)
}

#[test]
fn a_2d_case_slices_the_girder_and_builds_its_shell() {
    let case = load_case(&fixture("mesh_girder_2d.yaml"), &[]).expect("loads");
    let Solid::Mesh(wall) = &case.walls[1] else {
        panic!("expected a mesh wall")
    };
    let section = wall
        .geometry
        .section
        .as_ref()
        .expect("a 2D case slices the mesh");
    // Upside-down trapezoid: (0.10 + 0.06)/2 × 0.05 m².
    assert!(
        (section.area() - 0.004).abs() < 1e-9,
        "area {}",
        section.area()
    );
    let support = 3.0 * case.resolution.d0;
    let (fluid, walls, report) = scenario::build::<2>(&case, support).expect("builds");
    let girder: Vec<usize> = (0..walls.len()).filter(|&w| walls.solid[w] == 1).collect();
    assert!(!girder.is_empty() && fluid.len() == report.fluid);
    // Side tags only on a solid with a part thinner than the support (ARCHITECTURE, forces).
    let sided = section.thinnest() < support;
    for &w in &girder {
        assert_eq!(walls.side[w] != NO_SIDE, sided, "side tag of wall {w}");
        assert!(walls.dist[w] > 0.0 && walls.dist[w] < support);
        let x = walls.pos[w];
        assert!(
            section.contains([x[0], x[1]]),
            "girder wall {w} outside the section"
        );
    }
    // Filled 2D voxel area at d₀ = L/40 (L = 0.10 m width) within 1 %.
    let d0 = 0.10 / 40.0;
    let shape = Shape::<2>::Section(section.clone());
    let (lo, hi) = section.bounds();
    let lo = Vector::<2>::new(lo[0] - 0.01, lo[1] - 0.01);
    let hi = Vector::<2>::new(hi[0] + 0.01, hi[1] + 0.01);
    let lattice = Lattice {
        origin: lo + Vector::<2>::new(0.3, 0.7) * d0,
        d0,
    };
    let n = voxelize::filled(&shape, &lattice, &lo, &hi).len();
    let err = (n as f64 * d0 * d0 - 0.004).abs() / 0.004;
    println!("2D trapezoid section: area error {:.3} %", 100.0 * err);
    assert!(err < 0.01, "area error {err}");
}

#[test]
fn a_3d_case_places_the_mm_girder_and_builds_its_shell() {
    let case = load_case(&fixture("mesh_girder_3d.yaml"), &[]).expect("loads");
    let Solid::Mesh(wall) = &case.walls[1] else {
        panic!("expected a mesh wall")
    };
    // 8.6 m wide in mm × 0.001 (units) × 0.01 (scale) = 0.086 m, centred at x = 0.15.
    assert!((wall.geometry.solid.hi[0] - wall.geometry.solid.lo[0] - 0.086).abs() < 1e-9);
    assert!(((wall.geometry.solid.hi[0] + wall.geometry.solid.lo[0]) / 2.0 - 0.15).abs() < 1e-9);
    assert!(
        wall.geometry.solid.warnings.is_empty(),
        "{:?}",
        wall.geometry.solid.warnings
    );
    let (_, walls, _) = scenario::build::<3>(&case, 3.0 * case.resolution.d0).expect("builds");
    assert!((0..walls.len()).any(|w| walls.solid[w] == 1));
}

/// Tolerance 0.5 % (the issue's) between the divergence-theorem mass properties and a sum
/// over lattice cells at d₀ = 4 cm (5 across the thinnest part, the 0.20 m web). The girder is
/// turned 17° about y so that no thin plate lies along the lattice: an aligned 0.22 m slab
/// counts a whole number of layers (9 at d₀ = 2.5 cm, +2.3 %), a bias of the lattice, not of
/// either computation (measured: +1.18 % on the mass aligned, 0.05 % turned).
#[test]
fn real_girder_mass_properties_match_a_fine_particle_sum() {
    let mut mesh = generate::girder_real_segment();
    Placement {
        rotate_deg: [0.0, 17.0, 0.0],
        translate: [1.0, 2.0, 3.0],
        ..Default::default()
    }
    .apply(&mut mesh.vertices);
    let solid = MeshSolid::from_mesh(mesh, Path::new("real.stl"), "m").expect("valid");
    let density = 2500.0;
    let exact = solid.mass_properties(density);
    let d0 = 0.04;
    let lo = Vector::<3>::from_iterator(solid.lo.iter().map(|c| c - d0));
    let hi = Vector::<3>::from_iterator(solid.hi.iter().map(|c| c + d0));
    let lattice = Lattice {
        origin: lo + Vector::<3>::new(0.37, 0.11, 0.23) * d0,
        d0,
    };
    let shape = Shape::<3>::Mesh(Arc::new(solid));
    let points: Vec<[f64; 3]> = voxelize::filled(&shape, &lattice, &lo, &hi)
        .iter()
        .map(|p| [p[0], p[1], p[2]])
        .collect();
    let sum = mass::point_mass_properties(&points, d0, density);
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    println!(
        "mass: mesh {:.6e} kg, particles {:.6e} kg",
        exact.mass, sum.mass
    );
    assert!(
        rel(sum.mass, exact.mass) < 0.005,
        "mass {} vs {}",
        sum.mass,
        exact.mass
    );
    let size = 12.2;
    for k in 0..3 {
        assert!(
            (sum.centre[k] - exact.centre[k]).abs() < 0.005 * size,
            "centre {k}"
        );
    }
    let scale = exact
        .inertia
        .iter()
        .flatten()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    for a in 0..3 {
        for b in 0..3 {
            let (s, e) = (sum.inertia[a][b], exact.inertia[a][b]);
            println!("I[{a}][{b}]: mesh {e:.6e}, particles {s:.6e}");
            assert!(
                (s - e).abs() < 0.005 * scale,
                "inertia [{a}][{b}] {s} vs {e}"
            );
        }
    }
}

/// At the re-entrant edge where a web meets the slab underside (web face x = −1.15 m, slab
/// underside z = 1.38 m), wall particles inside the slab above the web's face have the edge
/// itself as their closest surface point; their markers are the point reflection through it,
/// x_v = 2c − x, in the fluid's corner (within 1e-9 m: f64 projections).
#[test]
fn markers_of_particles_at_a_reentrant_edge_reflect_through_the_edge() {
    let solid = MeshSolid::from_mesh(generate::girder_real_segment(), Path::new("r.stl"), "m")
        .expect("valid");
    let edge = [-1.15, 1.38];
    for (a, b) in [(0.01, 0.03), (0.03, 0.01), (0.04, 0.04), (0.05, 0.02)] {
        let x = [edge[0] + a, 0.7, edge[1] + b];
        let (s, n, _) = solid.distance_face(x);
        let d = f64::hypot(a, b);
        assert!((s + d).abs() < 1e-12, "s {s}, expected {}", -d);
        let marker: Vec<f64> = (0..3).map(|k| x[k] + 2.0 * d * n[k]).collect();
        assert!((marker[0] - (edge[0] - a)).abs() < 1e-9, "{marker:?}");
        assert!((marker[1] - 0.7).abs() < 1e-9, "{marker:?}");
        assert!((marker[2] - (edge[1] - b)).abs() < 1e-9, "{marker:?}");
        assert!(solid.distance_face([marker[0], marker[1], marker[2]]).0 > 0.0);
    }
}

/// A plate 2 d₀ thick (the kernel support is 2.6 d₀) with water on both sides: after the side
/// rule no fluid particle over the plate pairs with a wall particle of the other side or
/// with fluid on the other side, and no marker reads fluid of the other side; without it such
/// pairs exist (so the test can fail). Water beyond the plate's edges is beside it, not on a
/// side: it reads the edge's particles whatever their normal (isph::side_rule). Returns the
/// crossing pairs without and with the rule.
fn across_a_plate<const D: usize>(
    fixture_name: &str,
    lo: [f64; 3],
    hi: [f64; 3],
) -> (usize, usize) {
    use washout::config::model::{MeshGeometry, MeshWall};
    use washout::isph::{Neighborhood, Params};
    let mut case = load_case(&fixture(fixture_name), &[]).expect("loads");
    let (bottom, top) = (lo[2], hi[2]);
    let plate = generate::cuboid(lo, hi);
    let solid = Arc::new(MeshSolid::from_mesh(plate, Path::new("plate.stl"), "m").expect("valid"));
    let section =
        (D == 2).then(|| Arc::new(washout::geometry::Section::slice(&solid, 0.0).expect("cut")));
    case.walls[1] = Solid::Mesh(MeshWall {
        geometry: MeshGeometry {
            file: "plate.stl".into(),
            placement: Placement::default(),
            solid,
            section,
        },
        fill: false,
        density: 7850.0,
    });
    let Solid::Tank { max, .. } = &case.walls[0] else {
        panic!("the fixture's first wall is its tank")
    };
    case.fluid.regions[0].max[D - 1] = max[D - 1] - 0.05;
    case.fluid.regions[0].carve = true;
    let par = Params::<D>::from_case(&case);
    let (fluid, walls, _) = scenario::build::<D>(&case, par.radius).expect("builds");
    let nb = Neighborhood::for_fluid(&par, &fluid, &walls);
    // Over the plate's footprint (x, and y in 3D): 1 above it, -1 below, 0 elsewhere.
    let side_of = |x: &Vector<D>| {
        let z = x[D - 1];
        let over = (0..D - 1).all(|k| (lo[k]..=hi[k]).contains(&x[k]));
        if !over {
            0
        } else if z > top {
            1
        } else if z < bottom {
            -1
        } else {
            0
        }
    };
    // The side a plate wall particle serves: the face of its normal (edges excluded).
    let serves = |w: usize| {
        let n = walls.normal[w];
        if n[D - 1].abs() > 0.99 {
            n[D - 1].signum() as i32
        } else {
            0
        }
    };
    let plate_walls: Vec<usize> = (0..walls.len()).filter(|&w| walls.solid[w] == 1).collect();
    assert!(
        plate_walls.iter().any(|&w| serves(w) == 1) && plate_walls.iter().any(|&w| serves(w) == -1)
    );
    let crossing = |list: &washout::neighbors::NeighborList| {
        let mut n = 0;
        for f in 0..fluid.len() {
            let sf = side_of(&fluid.pos[f]);
            for &j in list.of(f) {
                let Some(w) = (j as usize).checked_sub(fluid.len()) else {
                    if sf * side_of(&fluid.pos[j as usize]) < 0 {
                        n += 1;
                    }
                    continue;
                };
                if walls.solid[w] == 1 && serves(w) != 0 && sf != 0 && serves(w) != sf {
                    n += 1;
                }
            }
        }
        n
    };
    let mut marker_crossing = 0;
    for &w in &plate_walls {
        for &j in nb.walls.of(w) {
            let j = j as usize;
            if j < fluid.len() && serves(w) != 0 && side_of(&fluid.pos[j]) == -serves(w) {
                marker_crossing += 1;
            }
        }
    }
    assert_eq!(
        marker_crossing, 0,
        "markers reading fluid of the other side"
    );
    let unfiltered = washout::neighbors::build(&fluid.pos, &nb.all_pos, par.radius, &par.periodic);
    (crossing(&unfiltered), crossing(&nb.fluid))
}

#[test]
fn across_a_plate_thinner_than_the_support_no_fluid_reads_the_other_side() {
    let (unfiltered, filtered) =
        across_a_plate::<2>("mesh_girder_2d.yaml", [0.3, -0.05, 0.30], [0.7, 0.05, 0.31]);
    println!("2D: pairs across the plate: {unfiltered} unfiltered, {filtered} filtered");
    assert!(
        unfiltered > 0,
        "the set-up must have pairs across the plate"
    );
    assert_eq!(filtered, 0);
}

/// The same in 3D (issue 4's thin parts): a plate 2 d₀ thick in the 3D tank, water above and
/// below it, the side tags from the mesh's faces.
#[test]
fn across_a_3d_plate_thinner_than_the_support_no_fluid_reads_the_other_side() {
    let (unfiltered, filtered) = across_a_plate::<3>(
        "mesh_girder_3d.yaml",
        [0.08, -0.03, 0.08],
        [0.22, 0.03, 0.10],
    );
    println!("3D: pairs across the plate: {unfiltered} unfiltered, {filtered} filtered");
    assert!(
        unfiltered > 0,
        "the set-up must have pairs across the plate"
    );
    assert_eq!(filtered, 0);
}
