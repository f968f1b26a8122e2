//! Design-code estimates of the tsunami force on a girder, for the report's comparison beside
//! the simulated peak (issue #7). Order-of-magnitude cross-checks, not validation targets: the
//! sources and their confidence are in `tests/data/design/` (copied from the shared
//! validation data with their header comments).
//!
//! - [`jra`]: the drag formula F = ½ ρ C_D U² A with the Japanese highway-bridge
//!   specification's drag coefficient as a function of the girder's width/depth ratio B/D.
//! - [`fema`]: FEMA P-646's hydrodynamic drag, impulsive (surge) and buoyant forces.

pub mod error;
pub mod fema;
pub mod girder;
pub mod jra;

pub use error::DesignError;
pub use girder::{estimates, Estimate, Girder};
