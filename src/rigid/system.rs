//! A rigid body with its supports: the unit the fluid coupling advances once per fluid step.
//!
//! One step: kick the body with the external wrench and its weight, solve the support
//! reactions at the velocity level ([`super::solver`]), break anchors loaded beyond their
//! capacity, then drift. An anchor that breaks is removed and the step's reactions are solved
//! again from the kicked velocities, so the load it dropped passes to the other supports (or
//! to the body's motion) in the same step; with several overloaded anchors the most overloaded
//! breaks first and the rest are checked against the redistributed load.

use super::body::{RigidBody, Wrench};
use super::solver::{solve, SolveReport, SolverSettings};
use super::supports::{Support, SupportKind, Touch};
use crate::Vector;
use nalgebra::Vector3;

#[derive(Debug, Clone, PartialEq)]
pub struct RigidSystem<const D: usize> {
    pub body: RigidBody<D>,
    pub supports: Vec<Support<D>>,
    pub settings: SolverSettings,
    /// (V^{n+1} − Vⁿ)/Δt and (ω^{n+1} − ωⁿ)/Δt of the last step, supports included: the
    /// starting guess of the next step's coupling sub-iterations.
    pub acceleration: Vector<D>,
    pub angular_acceleration: Vector3<f64>,
    /// The contact points of its touch supports for the next step (coupling::collide finds
    /// them from the pose before each fluid step); empty without touch supports, not kept in
    /// checkpoints.
    pub touches: Vec<Touch<D>>,
}

/// What a step did.
#[derive(Debug, Clone, PartialEq)]
pub struct StepReport {
    /// The last solve of the step.
    pub solve: SolveReport,
    /// Indices of the supports that broke in this step, in the order they broke.
    pub broke: Vec<usize>,
}

impl<const D: usize> RigidSystem<D> {
    pub fn new(body: RigidBody<D>, supports: Vec<Support<D>>) -> Self {
        RigidSystem {
            body,
            supports,
            settings: SolverSettings::default(),
            acceleration: Vector::zeros(),
            angular_acceleration: Vector3::zeros(),
            touches: Vec::new(),
        }
    }

    /// Advances by `dt` under `external` (e.g. the fluid's wrench, constant over the step) and
    /// the weight m g.
    pub fn step(&mut self, external: &Wrench<D>, gravity: &Vector<D>, dt: f64) -> StepReport {
        self.step_drifting(external, gravity, dt, 0.0)
    }

    /// [`Self::step`] with the pose moved by (1 + θ) V^{n+1} − θ Vⁿ (and the same blend of
    /// the angular momentum): the position update of the fluid (isph::step), so that water
    /// moving with a wall stays where the wall is. θ = 0 is symplectic Euler (V^{n+1}); a pose
    /// moved so while the water beside it used the fluid's θ fell θ Δt ΔV behind the water each
    /// step: behind a moving face the water piled into the wall and pushed the body on, a force
    /// in phase with the velocity that drove a body free to turn into a growing oscillation
    /// (ARCHITECTURE.md).
    pub fn step_drifting(
        &mut self,
        external: &Wrench<D>,
        gravity: &Vector<D>,
        dt: f64,
        theta: f64,
    ) -> StepReport {
        let (v0, w0) = (self.body.velocity, self.body.angular_velocity());
        let l0 = self.body.angular_momentum;
        let mut wrench = *external;
        wrench.force += gravity * self.body.mass;
        self.body.kick(&wrench, dt);
        let kicked = self.body.clone();
        let mut broke = Vec::new();
        let solve = loop {
            let report = solve(
                &mut self.body,
                &mut self.supports,
                &self.touches,
                &self.settings,
                dt,
            );
            match self.most_overloaded_anchor() {
                Some(k) => {
                    self.supports[k].broken = true;
                    self.supports[k].force = Vector::zeros();
                    broke.push(k);
                    self.body = kicked.clone();
                }
                None => break report,
            }
        };
        let v = self.body.velocity * (1.0 + theta) - v0 * theta;
        let l = self.body.angular_momentum * (1.0 + theta) - l0 * theta;
        self.body.drift_at(&v, &l, dt);
        self.acceleration = (self.body.velocity - v0) / dt;
        self.angular_acceleration = (self.body.angular_velocity() - w0) / dt;
        StepReport { solve, broke }
    }

    /// The intact anchor with the largest |F| / capacity above 1, if any.
    fn most_overloaded_anchor(&self) -> Option<usize> {
        let mut worst = (None, 1.0);
        for (k, s) in self.supports.iter().enumerate() {
            if let SupportKind::Anchor { capacity, .. } = s.kind {
                let overload = s.force.norm() / capacity;
                if !s.broken && overload > worst.1 {
                    worst = (Some(k), overload);
                }
            }
        }
        worst.0
    }

    /// Kinetic plus potential energy, −m g·X (J; J/m in 2D).
    pub fn energy(&self, gravity: &Vector<D>) -> f64 {
        self.body.kinetic_energy() - self.body.mass * gravity.dot(&self.body.position)
    }
}
