//! Bad meshes: each problem has its own clear error (or, when it can be fixed or is only
//! suspicious, a warning), and no input makes the loader panic.

use std::path::Path;
use washout::geometry::{generate, stl, stl::RawMesh, MeshSolid, Placement, Units};

fn load(mesh: RawMesh) -> Result<MeshSolid, String> {
    MeshSolid::from_mesh(mesh, Path::new("bad.stl"), "m").map_err(|e| e.to_string())
}

fn cube() -> RawMesh {
    generate::cuboid([0.0; 3], [1.0, 1.0, 1.0])
}

fn expect_error(mesh: RawMesh, part: &str) {
    match load(mesh) {
        Ok(_) => panic!("loaded; expected an error containing {part:?}"),
        Err(message) => {
            assert!(message.starts_with("bad.stl: "), "{message}");
            assert!(message.contains(part), "{message}");
        }
    }
}

#[test]
fn open_mesh_is_an_error_with_the_count_of_open_edges() {
    let mut mesh = cube();
    mesh.faces.pop();
    expect_error(mesh, "not watertight: 3 open edges");
}

#[test]
fn inconsistently_oriented_mesh_is_an_error() {
    let mut mesh = cube();
    mesh.faces[0].swap(1, 2);
    expect_error(mesh, "inconsistently oriented: 3 edges");
}

#[test]
fn inverted_mesh_is_flipped_with_a_warning() {
    let mut mesh = cube();
    for f in &mut mesh.faces {
        f.swap(1, 2);
    }
    let solid = load(mesh).expect("an inverted mesh is fixed");
    assert_eq!(solid.warnings.len(), 1, "{:?}", solid.warnings);
    assert!(
        solid.warnings[0].starts_with("inverted:"),
        "{:?}",
        solid.warnings
    );
    let volume = solid.mass_properties(1.0).volume;
    assert!((volume - 1.0).abs() < 1e-12, "volume {volume}");
    let (s, n, _) = solid.distance_face([0.5, 0.5, 0.9]);
    assert!(
        (s + 0.1).abs() < 1e-12 && (n[2] - 1.0).abs() < 1e-12,
        "{s} {n:?}"
    );
}

#[test]
fn degenerate_faces_are_an_error() {
    let mut mesh = cube();
    mesh.faces.push([0, 0, 1]);
    expect_error(mesh, "1 degenerate faces");
    let mut mesh = cube();
    mesh.vertices.push([0.5, 0.0, 0.0]);
    mesh.faces.push([0, 1, 8]);
    expect_error(mesh, "1 degenerate faces");
}

#[test]
fn duplicate_faces_are_an_error() {
    let mut mesh = cube();
    let copy = mesh.faces[3];
    mesh.faces.push(copy);
    expect_error(mesh, "1 duplicate faces");
}

#[test]
fn edges_in_more_than_two_faces_are_an_error() {
    let mut mesh = cube();
    let other = generate::cuboid([1.0, 0.0, 1.0], [2.0, 1.0, 2.0]);
    let base = mesh.vertices.len() as u32;
    mesh.vertices.extend(&other.vertices);
    mesh.faces
        .extend(other.faces.iter().map(|f| f.map(|i| i + base)));
    // Merge the shared edge's vertices as an STL reader would.
    let raw = stl::parse(&stl::to_binary(&mesh)).expect("binary STL");
    expect_error(raw, "not manifold: 1 edges in more than two faces");
}

#[test]
fn nan_vertex_is_an_error() {
    let mut mesh = cube();
    mesh.vertices[2][1] = f64::NAN;
    expect_error(mesh.clone(), "1 vertices with non-finite coordinates");
    let raw = stl::parse(&stl::to_binary(&mesh)).expect("a NaN is still a binary STL");
    expect_error(raw, "non-finite");
}

#[test]
fn empty_and_truncated_files_are_errors() {
    assert!(stl::parse(b"").unwrap_err().starts_with("empty file"));
    let bytes = stl::to_binary(&cube());
    let cut = &bytes[..bytes.len() - 7];
    let message = stl::parse(cut).unwrap_err();
    assert!(
        message.starts_with("truncated or corrupt binary STL: the header announces 12 triangles (684 bytes), the file has 677 bytes"),
        "{message}"
    );
    assert!(stl::parse(b"sol")
        .unwrap_err()
        .starts_with("not an STL file"));
    let ascii = stl::to_ascii(&cube(), "c");
    let message = stl::parse(&ascii[..ascii.len() / 2]).unwrap_err();
    assert!(message.starts_with("cannot parse ASCII STL"), "{message}");
    let message = stl::parse(b"solid x\nendsolid x\n").unwrap_err();
    assert!(message.contains("without triangles"), "{message}");
    let error = MeshSolid::load(Path::new("tests/data/none.stl"), &Placement::default())
        .unwrap_err()
        .to_string();
    assert!(
        error.starts_with("tests/data/none.stl: cannot read: "),
        "{error}"
    );
}

#[test]
fn wrong_units_give_a_suspicious_size_warning() {
    let real = generate::girder_real_segment();
    let mut mm = real.clone();
    for v in &mut mm.vertices {
        *v = v.map(|c| c * 1000.0);
    }
    // The real girder in mm read as metres: 12 km across.
    let solid = MeshSolid::from_mesh(mm, Path::new("g.stl"), "m").expect("valid");
    assert!(
        solid
            .warnings
            .iter()
            .any(|w| w.starts_with("suspicious size for `units: m`")),
        "{:?}",
        solid.warnings
    );
    // A flume model in metres read as mm: 0.1 mm across.
    let mut model = generate::girder_rect_model();
    Placement {
        units: Units::Millimetre,
        ..Default::default()
    }
    .apply(&mut model.vertices);
    let solid = MeshSolid::from_mesh(model, Path::new("m.stl"), "mm").expect("valid");
    assert!(
        solid
            .warnings
            .iter()
            .any(|w| w.starts_with("suspicious size for `units: mm`")),
        "{:?}",
        solid.warnings
    );
    // Right units: no warning.
    let solid = MeshSolid::from_mesh(real, Path::new("g.stl"), "m").expect("valid");
    assert!(solid.warnings.is_empty(), "{:?}", solid.warnings);
}

#[cfg(not(feature = "meshio"))]
#[test]
fn other_formats_without_the_meshio_feature_say_how_to_enable_it() {
    let error = MeshSolid::load(Path::new("geometry/girder.obj"), &Placement::default())
        .unwrap_err()
        .to_string();
    assert!(
        error.starts_with("geometry/girder.obj: `.obj` meshes are read through Python meshio"),
        "{error}"
    );
    assert!(error.contains("--features meshio"), "{error}");
}
