//! Mesh files by extension: STL natively (stl_io); OBJ, PLY, VTK/VTU, Gmsh and the other
//! formats meshio reads through Python meshio behind the cargo feature `meshio`.

use super::stl::{self, RawMesh};
use super::MeshError;
use std::path::Path;

/// Reads a surface mesh file in its own units.
pub fn read(path: &Path) -> Result<RawMesh, MeshError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .unwrap_or_default();
    if ext == "stl" {
        return stl::read(path);
    }
    other(path, &ext)
}

#[cfg(feature = "meshio")]
fn other(path: &Path, _ext: &str) -> Result<RawMesh, MeshError> {
    super::meshio::read(path)
}

#[cfg(not(feature = "meshio"))]
fn other(path: &Path, ext: &str) -> Result<RawMesh, MeshError> {
    Err(MeshError::new(
        path,
        format!(
            "`.{ext}` meshes are read through Python meshio, which this build does not include: \
             rebuild with `cargo build --release --features meshio` (needs python3 with \
             `pip install meshio numpy`), or export the mesh as STL"
        ),
    ))
}
