//! Solid geometry. For now the analytic solids a case file names (tanks, boxes, planes) as
//! signed-distance functions; STL meshes come with the voxelize stage (issue 4).

mod sdf;
pub use sdf::{Shape, Solids};
