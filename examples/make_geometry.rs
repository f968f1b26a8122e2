//! Regenerates the girder meshes in `geometry/` (see geometry/README.md):
//! `cargo run --release --example make_geometry [DIR]` (default DIR = geometry).

use std::path::PathBuf;
use washout::geometry::{generate, stl};

fn main() -> std::io::Result<()> {
    let dir = PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| "geometry".into()));
    std::fs::create_dir_all(&dir)?;
    let rect = generate::girder_rect_model();
    std::fs::write(
        dir.join("girder_rect_model.stl"),
        stl::to_ascii(&rect, "girder_rect_model"),
    )?;
    let trapezoid = generate::girder_trapezoid_model();
    std::fs::write(
        dir.join("girder_trapezoid_model.stl"),
        stl::to_binary(&trapezoid),
    )?;
    let mut real = generate::girder_real_segment();
    for v in &mut real.vertices {
        *v = v.map(|c| c * 1000.0);
    }
    std::fs::write(
        dir.join("girder_real_segment_mm.stl"),
        stl::to_binary(&real),
    )?;
    let cylinder = generate::cylinder(0.1, 96, -0.05, 0.05);
    std::fs::write(dir.join("cylinder_r100mm.stl"), stl::to_binary(&cylinder))?;
    let sphere = generate::icosphere([0.0; 3], 0.1, 4);
    std::fs::write(dir.join("sphere_r100mm.stl"), stl::to_binary(&sphere))?;
    for (name, mesh) in [
        ("sphere", &sphere),
        ("cylinder", &cylinder),
        ("rect", &rect),
        ("trapezoid", &trapezoid),
        ("real (mm)", &real),
    ] {
        println!(
            "{name}: {} vertices, {} faces",
            mesh.vertices.len(),
            mesh.faces.len()
        );
    }
    Ok(())
}
