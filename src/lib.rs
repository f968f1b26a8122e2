//! washout: stabilised incompressible SPH (Tanabe, Asai et al.) with virtual-marker walls,
//! for tsunami forces on bridge girders. See ARCHITECTURE.md for the map of modules.

pub mod analysis;
pub mod app;
pub mod bench;
pub mod boundary;
pub mod calibrate;
pub mod check;
pub mod cli;
pub mod config;
pub mod cost;
pub mod coupling;
pub mod design;
pub mod forces;
pub mod fuzz;
pub mod gauge_placement;
pub mod geometry;
pub mod interrupt;
pub mod io;
pub mod isph;
pub mod kernel;
pub mod linalg;
pub mod neighbors;
pub mod particles;
pub mod post;
pub mod reduce;
pub mod report;
pub mod rigid;
pub mod scenario;
pub mod simulation;
pub mod stages;
pub mod study;
pub mod voxelize;
pub mod water_level;

/// A point or vector in D dimensions. 2D cases live in the x–z plane: component 1 is z.
pub type Vector<const D: usize> = nalgebra::SVector<f64, D>;
/// A D×D matrix (velocity gradients, mirror tensors).
pub type Matrix<const D: usize> = nalgebra::SMatrix<f64, D, D>;
