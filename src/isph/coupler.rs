//! The hook through which moving bodies take part in a step (coupling::Relaxation): after the
//! pressure solve the step hands the fluid's loads to the coupler, which sets the wall
//! particles' accelerations for them; while it is not converged the step solves again with the
//! new Neumann right-hand sides (the matrix does not depend on the wall acceleration).

use super::WallForce;
use crate::particles::WallSet;
use crate::rigid::RigidSystem;
use crate::Vector;

pub trait Coupler<const D: usize> {
    /// (solid, point moments are taken about) of every body, in the order of `bodies`.
    fn load_points(&self, bodies: &[RigidSystem<D>]) -> Vec<(u16, Vector<D>)>;

    /// Each body's pressure load (force, moment about its centre of mass) from the wall
    /// pressures `p_wall` of the current iterate: the surface integral at its face.
    fn pressure_loads(
        &self,
        par: &super::Params<D>,
        bodies: &[RigidSystem<D>],
        walls: &WallSet<D>,
        p_wall: &[f64],
    ) -> Vec<(Vector<D>, [f64; 3])>;

    /// Takes the loads of the current wall accelerations and sets new ones; true when they
    /// agree with the loads (the last loads are then the step's).
    fn relax(
        &mut self,
        bodies: &[RigidSystem<D>],
        walls: &mut WallSet<D>,
        loads: &[WallForce<D>],
        dt: f64,
    ) -> bool;
}
