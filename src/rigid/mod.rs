//! Rigid bodies and their supports, without fluid (issue 6): the force-based Newton–Euler
//! coupling of DESIGN.md §2 goes beyond the paper's passively moving solid (§5.1) with a body
//! advanced from the fluid's wrench and held by bearings, side stoppers, anchors and the ground.
//!
//! - [`body`]: the body, its pose and momenta, the symplectic Euler step, body-frame offsets
//!   to world points and point velocities (for wall particles and virtual markers);
//! - [`placement`]: the pose frozen for a step, to place many offsets at once;
//! - [`rotation`]: the torque-free rotation (Dullweber–Leimkuhler–McLachlan splitting);
//! - [`inertia`]: principal moments and axes;
//! - [`frame`]: 2D bodies in the x–z plane turning about y, as 3D angular vectors;
//! - [`supports`]: one-sided contacts with Coulomb friction (bearings, stoppers, ground) and
//!   breakable anchors;
//! - [`solver`]: their reactions by projected Gauss–Seidel on velocity-level impulses;
//! - [`system`]: a body with its supports, stepped once per fluid step;
//! - [`codec`]: checkpoint encoding.
//!
//! ARCHITECTURE.md, "Rigid bodies and supports (issue 6)", says why the contacts are solved
//! at the velocity level.

pub mod body;
pub mod codec;
pub mod frame;
pub mod inertia;
pub mod placement;
pub mod rotation;
pub mod solver;
pub mod supports;
pub mod system;

#[cfg(test)]
mod tests;

pub use body::{RigidBody, Wrench};
pub use codec::{decode_rigid, encode_rigid};
pub use inertia::Inertia;
pub use placement::Placement;
pub use solver::{SolveReport, SolverSettings};
pub use supports::{Plane, Seat, Support, SupportKind, Touch};
pub use system::{RigidSystem, StepReport};
