//! The projection ISPH step of the paper (§2) with the boundary of §3, as a short sequence
//! of named phases (DESIGN §2). Each phase is one function in its own file.

mod contact;
mod corrector;
mod coupler;
pub mod density;
mod forces;
mod health;
mod neighborhood;
mod params;
mod ppe;
mod predictor;
mod shifting;
mod side_rule;
mod sps;
mod state;
mod step;
mod timestep;
pub mod wall_law;

pub use coupler::Coupler;
pub use density::density_and_surface;
pub use forces::{moment, wall_forces, WallForce};
pub use health::{BlowUpError, FIXED_DT_COURANT_BREAK};
pub use neighborhood::Neighborhood;
pub use params::{lattice_kernel_sum, GradientForm, Params};
pub use state::State;
pub use step::{step, PhaseTimes, StepReport};
pub use timestep::{initial_dt, limit as timestep_limit};
