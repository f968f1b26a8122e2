//! Everything that evolves: particle sets, time, step counter, Δt controller state.

use crate::particles::{FluidSet, WallSet};
use crate::rigid::RigidSystem;
use crate::scenario::flow::Flow;

#[derive(Debug, Clone)]
pub struct State<const D: usize> {
    pub fluid: FluidSet<D>,
    pub walls: WallSet<D>,
    pub time: f64,
    pub step: u64,
    /// The Δt the next step will take.
    pub dt: f64,
    /// Largest explicit force per unit mass |ν∇²u + g| of the last step (Δt force limit).
    pub f_max: f64,
    /// Eddy viscosity per fluid particle (zero without SPS).
    pub nu_t: Vec<f64>,
    /// The rigid bodies moved by the fluid, in the order of the case's walls that have a
    /// `body` (coupling::Coupling places their wall particles).
    pub bodies: Vec<RigidSystem<D>>,
    /// The open boundaries' counters (scenario::flow).
    pub flow: Flow,
    /// ∇p/ρ of each fluid particle in the last step, in the fluid set's order at its end
    /// (the pressure part of a PMS body's load, coupling::pms); not kept in checkpoints.
    pub pressure_accel: Vec<crate::Vector<D>>,
    /// The water particles the last step left in a gap too narrow for them
    /// (isph::contact::SQUEEZE_GAP), in the fluid set's order at its end, deleted by
    /// scenario::flow::exchange; not kept in checkpoints.
    pub squeezed: Vec<u32>,
}
