//! Solid geometry: analytic solids (tanks, boxes, planes) and closed triangle meshes (STL),
//! each as a signed-distance function; meshes are checked, placed in the case frame, and
//! sliced for 2D cases. Mass properties of a mesh by the divergence theorem.

mod checks;
pub mod generate;
mod import;
pub mod mass;
mod mesh;
#[cfg(feature = "meshio")]
mod meshio;
mod sdf;
mod section;
pub mod stl;
mod surface;
mod transform;

pub use checks::PLAUSIBLE_SIZE;
pub use mesh::MeshSolid;
pub use sdf::{Shape, Solids};
pub use section::{Section, SectionMass, Segment};
pub use surface::{samples as surface_samples, SurfaceSample};
pub use transform::{Placement, Units};

use std::path::{Path, PathBuf};

/// A mesh that cannot be used, with the file it came from.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}: {message}", file.display())]
pub struct MeshError {
    pub file: PathBuf,
    pub message: String,
}

impl MeshError {
    pub fn new(file: &Path, message: impl Into<String>) -> Self {
        MeshError {
            file: file.to_path_buf(),
            message: message.into(),
        }
    }
}

impl PartialEq for MeshSolid {
    fn eq(&self, other: &Self) -> bool {
        self.source == other.source && self.mesh == other.mesh
    }
}
