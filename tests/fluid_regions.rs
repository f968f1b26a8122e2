//! Fluid regions given by a closed mesh: the water fills the mesh's inside (lattice volume
//! within 1 % of the mesh volume at d₀ = L/40) and is carved around the solids like a box.

mod common;

use std::fs;
use std::path::{Path, PathBuf};
use washout::config::load_case;
use washout::geometry::{generate, mass, stl, Placement, Section};
use washout::isph::Params;
use washout::scenario;

/// Write `mesh.stl` and `case.yaml` (with `fluid` and `walls` as given) into a fresh folder.
fn case_with(tag: &str, mesh: &stl::RawMesh, dim: usize, body: &str) -> PathBuf {
    let dir = common::temp_dir(tag);
    fs::write(dir.join("mesh.stl"), stl::to_binary(mesh)).unwrap();
    let file = dir.join("case.yaml");
    let text = format!(
        "version: 1\ncase: {tag}\ndimension: {dim}\n{body}\nresolution:\n  d0: 0.005\n\
         simulate:\n  end_time: 1.0\n"
    );
    fs::write(&file, text).unwrap();
    file
}

fn fluid_volume(file: &Path, dim: usize) -> (f64, scenario::SetupReport) {
    let case = load_case(file, &[]).unwrap_or_else(|e| panic!("{e}"));
    let d0 = case.resolution.d0;
    let report = match dim {
        2 => scenario::build::<2>(&case, Params::<2>::from_case(&case).radius).map(|b| b.2),
        _ => scenario::build::<3>(&case, Params::<3>::from_case(&case).radius).map(|b| b.2),
    }
    .unwrap_or_else(|e| panic!("{e}"));
    (report.fluid as f64 * d0.powi(dim as i32), report)
}

fn assert_within_one_percent(particles: f64, mesh: f64) {
    let rel = (particles - mesh) / mesh;
    println!(
        "fluid volume {particles:.6e}, mesh {mesh:.6e}: {:+.3} %",
        100.0 * rel
    );
    assert!(
        rel.abs() < 0.01,
        "fluid volume {particles:.6e} vs mesh {mesh:.6e}: {:.3} %",
        100.0 * rel
    );
}

/// A sphere of diameter L = 0.2 m at d₀ = L/40 in a 3D tank.
#[test]
fn a_sphere_region_holds_the_sphere_volume() {
    let sphere = generate::icosphere([0.0, 0.0, 0.0], 0.1, 4);
    let body = "fluid:\n  regions:\n    - mesh: { file: mesh.stl, translate: [0.5, 0.5, 0.4] }\n\
                walls:\n  - tank: { min: [0.0, 0.0, 0.0], max: [1.0, 1.0, 1.0] }";
    let (volume, _) = fluid_volume(&case_with("region-sphere", &sphere, 3, body), 3);
    assert_within_one_percent(volume, mass::signed_volume(&sphere));
}

/// A cube of side L = 0.2 m turned about all three axes, at d₀ = L/40.
#[test]
fn a_turned_cube_region_holds_the_cube_volume() {
    let cube = generate::cuboid([-0.1; 3], [0.1; 3]);
    let body = "fluid:\n  regions:\n    - mesh: { file: mesh.stl, rotate_deg: [20, 30, 10], \
                translate: [0.5, 0.5, 0.4] }\n\
                walls:\n  - tank: { min: [0.0, 0.0, 0.0], max: [1.0, 1.0, 1.0] }";
    let (volume, _) = fluid_volume(&case_with("region-cube", &cube, 3, body), 3);
    assert_within_one_percent(volume, 0.2f64.powi(3));
}

/// 2D: the section at y = 0 of a cube turned 30° about y, a turned square of area L².
#[test]
fn a_turned_square_section_region_holds_its_area() {
    let cube = generate::cuboid([-0.1; 3], [0.1; 3]);
    let body = "fluid:\n  regions:\n    - mesh: { file: mesh.stl, rotate_deg: [0, 30, 0], \
                translate: [0.5, 0.0, 0.25], slice_y: 0.0 }\n\
                walls:\n  - tank: { min: [0.0, 0.0], max: [1.0, 0.5] }";
    let file = case_with("region-square", &cube, 2, body);
    let (area, _) = fluid_volume(&file, 2);
    let mut turned = cube.clone();
    Placement {
        rotate_deg: [0.0, 30.0, 0.0],
        ..Placement::default()
    }
    .apply(&mut turned.vertices);
    let solid = washout::geometry::MeshSolid::from_mesh(turned, Path::new("t.stl"), "m").unwrap();
    let section = Section::slice(&solid, 0.0).unwrap();
    assert!((section.area() - 0.04).abs() < 1e-12);
    assert_within_one_percent(area, section.area());
}

const OVERLAP: &str =
    "fluid:\n  regions:\n    - mesh: { file: mesh.stl, slice_y: 0.0 }\n      CARVE\n\
                       walls:\n  - tank: { min: [0.0, 0.0], max: [1.0, 0.5] }\n\
                       \x20 - box: { min: [0.5, 0.0], max: [0.8, 0.2] }";

/// The region [0.2, 0.6] × [0.1, 0.3] overlaps the box [0.5, 0.8] × [0, 0.2] on 0.1 × 0.1.
fn overlap_case(tag: &str, carve: bool) -> PathBuf {
    let slab = generate::cuboid([0.2, -0.1, 0.1], [0.6, 0.1, 0.3]);
    let body = OVERLAP.replace("CARVE", &format!("carve: {carve}"));
    case_with(tag, &slab, 2, &body)
}

#[test]
fn a_mesh_region_overlapping_a_wall_is_rejected_without_carve() {
    let file = overlap_case("region-overlap", false);
    let case = load_case(&file, &[]).unwrap_or_else(|e| panic!("{e}"));
    let Err(err) = scenario::build::<2>(&case, Params::<2>::from_case(&case).radius) else {
        panic!("the region overlaps the box: expected an error");
    };
    let message = err.to_string();
    assert!(
        message.contains("fluid.regions[0] overlaps walls[1]") && message.contains("carve: true"),
        "{message}"
    );
}

#[test]
fn a_mesh_region_overlapping_a_wall_is_carved_with_carve() {
    let (area, report) = fluid_volume(&overlap_case("region-carve", true), 2);
    // Lattice points at (i + ½) d₀ from (0.2, 0.1): 80 × 40 in the region, 20 × 20 in the box.
    assert_eq!(report.dropped, 400);
    assert_eq!(report.fluid, 2800);
    assert!((area - 0.07).abs() < 1e-12, "{area}");
}
