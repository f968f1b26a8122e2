//! With `--features meshio`: an OBJ and a VTU of the same girder give the same particles as
//! its STL (`PYO3_PYTHON=python3 cargo test --release --features meshio --test meshio_formats`).
#![cfg(feature = "meshio")]

use std::fmt::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use washout::geometry::{generate, stl, MeshSolid, Placement, Shape, Solids};
use washout::voxelize::{self, Lattice};
use washout::Vector;

fn particles(path: &Path) -> Vec<(Vector<3>, Vector<3>, f64, u16)> {
    let solid = MeshSolid::load(path, &Placement::default()).expect("loads");
    let d0 = 0.0025;
    let lo = Vector::<3>::new(-0.07, -0.07, -0.01);
    let hi = Vector::<3>::new(0.07, 0.07, 0.07);
    let lattice = Lattice {
        origin: lo + Vector::<3>::new(0.13, 0.29, 0.41) * d0,
        d0,
    };
    let solids = Solids {
        shapes: vec![Shape::Mesh(Arc::new(solid))],
        filled: vec![false],
    };
    let w = voxelize::walls(&solids, &lattice, &lo, &hi, 3.0 * d0);
    (0..w.len())
        .map(|i| (w.pos[i], w.normal[i], w.dist[i], w.solid[i]))
        .collect()
}

#[test]
fn obj_and_vtu_of_the_trapezoid_girder_give_the_particles_of_its_stl() {
    let dir: PathBuf = std::env::temp_dir().join(format!("washout-meshio-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let stl_path = dir.join("girder.stl");
    std::fs::write(
        &stl_path,
        stl::to_binary(&generate::girder_trapezoid_model()),
    )
    .unwrap();
    // The OBJ carries the STL's f32 coordinates, printed so that they read back exactly.
    let mesh = stl::read(&stl_path).unwrap();
    let mut obj = String::new();
    for v in &mesh.vertices {
        let _ = writeln!(obj, "v {} {} {}", v[0], v[1], v[2]);
    }
    for f in &mesh.faces {
        let _ = writeln!(obj, "f {} {} {}", f[0] + 1, f[1] + 1, f[2] + 1);
    }
    let obj_path = dir.join("girder.obj");
    std::fs::write(&obj_path, obj).unwrap();
    let vtu_path = dir.join("girder.vtu");
    let status = std::process::Command::new("python3")
        .args([
            "-c",
            "import meshio, sys; meshio.write(sys.argv[2], meshio.read(sys.argv[1]))",
        ])
        .arg(&obj_path)
        .arg(&vtu_path)
        .status()
        .expect("python3 runs");
    assert!(status.success(), "meshio converts the OBJ to VTU");
    let reference = particles(&stl_path);
    assert!(reference.len() > 1000);
    assert_eq!(particles(&obj_path), reference);
    assert_eq!(particles(&vtu_path), reference);
    let _ = std::fs::remove_dir_all(&dir);
}
