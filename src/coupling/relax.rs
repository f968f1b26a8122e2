//! Sub-iterations of the coupling with Aitken's dynamic relaxation (Küttler & Wall, Comput.
//! Mech. 43 (2008) 61, eq. 44), against the added-mass instability of light bodies: with the
//! wall acceleration lagged one step, a body whose added mass exceeds its own mass gains
//! energy each oscillation (measured: a box of 500 kg/m³ heaving in still water doubled its
//! amplitude within two periods and blew up).
//!
//! The unknown is every body's acceleration x = (A, α L) over the step (L = √(I/m), so that
//! both parts are in m/s²). An iteration sets the wall particles' accelerations from x, takes
//! the fluid's loads from the pressure solve, and advances a copy of the body with its weight
//! and supports to get x̃; the residual r = x̃ − x relaxes x ← x + ω r with
//! ω_k = −ω_{k−1} r_{k−1}·(r_k − r_{k−1}) / |r_k − r_{k−1}|². The first guess is the body's
//! acceleration over the previous step.

use super::{Coupling, Link};
use crate::isph::{Coupler, WallForce};
use crate::particles::WallSet;
use crate::rigid::{frame::spin, Placement, RigidSystem, Wrench};
use crate::Vector;
use nalgebra::Vector3;

/// Converged when |r| ≤ TOLERANCE |x̃| + FLOOR |g|. The floor must be far below the
/// accelerations of interest: an unresolved part of the lagged acceleration is explicit
/// coupling, and a buoyant box on a single anchor (free to turn) amplified pair-force noise
/// through its rotation into a blow-up with a floor of 10⁻³ |g|.
const TOLERANCE: f64 = 1e-3;
const FLOOR: f64 = 1e-7;
/// Sub-iterations at most per step.
const MAX_ITERATIONS: usize = 30;
/// ω of the first relaxation of a step.
const FIRST_OMEGA: f64 = 0.5;

pub struct Relaxation<'a, const D: usize> {
    coupling: &'a Coupling<D>,
    x: Vec<f64>,
    residual: Option<Vec<f64>>,
    omega: f64,
    iterations: usize,
    /// Whether the last step's sub-iterations stopped at MAX_ITERATIONS.
    pub stalled: bool,
}

impl<'a, const D: usize> Relaxation<'a, D> {
    pub fn new(coupling: &'a Coupling<D>, bodies: &[RigidSystem<D>]) -> Self {
        let x = bodies
            .iter()
            .flat_map(|s| unknowns(s, &s.acceleration, &s.angular_acceleration))
            .collect();
        Relaxation {
            coupling,
            x,
            residual: None,
            omega: FIRST_OMEGA,
            iterations: 0,
            stalled: false,
        }
    }
}

/// The gyration radius L = √(I_max/m) that scales α into m/s².
fn gyration<const D: usize>(s: &RigidSystem<D>) -> f64 {
    let i = match D {
        2 => s.body.inertia.moments.y,
        _ => s.body.inertia.moments.max(),
    };
    (i / s.body.mass).sqrt()
}

fn unknowns<const D: usize>(s: &RigidSystem<D>, a: &Vector<D>, alpha: &Vector3<f64>) -> Vec<f64> {
    let l = gyration(s);
    a.iter()
        .copied()
        .chain(alpha.iter().map(|x| x * l))
        .collect()
}

/// Sets the wall accelerations of `link` for body acceleration A and angular acceleration α:
/// a_w = A + α × r + ω × (ω × r), r the particle's world offset from the centre of mass.
fn set_accelerations<const D: usize>(
    link: &Link<D>,
    s: &RigidSystem<D>,
    x: &[f64],
    walls: &mut WallSet<D>,
) {
    let l = gyration(s);
    let a = Vector::<D>::from_fn(|k, _| x[k]);
    let alpha = Vector3::new(x[D], x[D + 1], x[D + 2]) / l;
    let pose = Placement::of(&s.body);
    for (k, &w) in link.particles.iter().enumerate() {
        let r = pose.rotation * link.pos[k];
        walls.wall_acc[w] = a + spin(&alpha, &r) + spin(&pose.omega, &spin(&pose.omega, &r));
    }
}

impl<const D: usize> Coupler<D> for Relaxation<'_, D> {
    fn load_points(&self, bodies: &[RigidSystem<D>]) -> Vec<(u16, Vector<D>)> {
        self.coupling.load_points(bodies)
    }

    fn pressure_loads(
        &self,
        par: &crate::isph::Params<D>,
        bodies: &[RigidSystem<D>],
        walls: &WallSet<D>,
        p_wall: &[f64],
    ) -> Vec<(Vector<D>, [f64; 3])> {
        self.coupling.pressure_loads(par, bodies, walls, p_wall)
    }

    fn relax(
        &mut self,
        bodies: &[RigidSystem<D>],
        walls: &mut WallSet<D>,
        loads: &[WallForce<D>],
        dt: f64,
    ) -> bool {
        let n = D + 3;
        // x̃: the acceleration the loads give a copy of each body (weight and supports too).
        let mut target = Vec::with_capacity(self.x.len());
        for (s, load) in bodies.iter().zip(loads) {
            let mut trial = s.clone();
            trial.step_drifting(
                &Wrench::from(load),
                &self.coupling.gravity,
                dt,
                self.coupling.theta,
            );
            target.extend(unknowns(
                s,
                &trial.acceleration,
                &trial.angular_acceleration,
            ));
        }
        let r: Vec<f64> = target.iter().zip(&self.x).map(|(t, x)| t - x).collect();
        let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
        let bound = TOLERANCE * norm(&target) + FLOOR * self.coupling.gravity.norm();
        self.iterations += 1;
        if norm(&r) <= bound || self.iterations >= MAX_ITERATIONS {
            self.stalled = norm(&r) > bound;
            return true;
        }
        if let Some(prev) = &self.residual {
            let dr: Vec<f64> = r.iter().zip(prev).map(|(a, b)| a - b).collect();
            let dd: f64 = dr.iter().map(|x| x * x).sum();
            if dd > 0.0 {
                let num: f64 = prev.iter().zip(&dr).map(|(a, b)| a * b).sum();
                self.omega = -self.omega * num / dd;
            }
        }
        for (x, ri) in self.x.iter_mut().zip(&r) {
            *x += self.omega * ri;
        }
        self.residual = Some(r);
        for (k, (link, s)) in self.coupling.links.iter().zip(bodies).enumerate() {
            set_accelerations(link, s, &self.x[k * n..(k + 1) * n], walls);
        }
        false
    }
}
