//! Fluid–rigid coupling, force-based (issue 6; DESIGN §2, beyond the paper's passively moving
//! solid of §5.1): each wall with a `body` is a Newton–Euler rigid body ([`crate::rigid`])
//! advanced once per fluid step by the fluid's force on it (the pressure integrated over its
//! face, face.rs, and the viscous pair forces of `isph::wall_forces`, with uⁿ and p^{n+1}),
//! its weight and its supports' reactions. Its wall particles, their normals and their
//! virtual markers keep their body-frame offsets from set-up (voxelised once, paper §3.1)
//! and are placed at the new pose
//! after each step, with the velocity of the body at the particle (the marker mirror of eq. 12
//! is taken relative to it) and the acceleration of the step just done (the Neumann condition
//! of a moving wall, ∂p/∂n̂ = ρ₀ (f − a_w)·n̂, in the next step's PPE).
//!
//! The coupling is explicit (staggered): the fluid step sees the body at rest relative to its
//! last velocity, and the body sees the fluid's load of that step. ARCHITECTURE.md ("Moving
//! bodies") gives its limit for light bodies, where the added mass exceeds the body's.

mod build;
mod collide;
mod face;
mod mass;
mod pms;
mod relax;
mod surface;

pub use build::rigid_system;
pub use mass::{body_mass, outline, BodyMass};
pub use pms::{particle_mass_properties, project};
pub use relax::Relaxation;
pub use surface::{body_surface, placed};

use crate::config::model::{BodyCoupling, Case};
use crate::geometry::stl::RawMesh;
use crate::isph::WallForce;
use crate::particles::{FluidSet, WallSet};
use crate::rigid::{Placement, RigidSystem, Wrench};
use crate::Vector;

/// A body's wall particles with their body-frame geometry.
#[derive(Debug, Clone)]
pub(crate) struct Link<const D: usize> {
    pub(crate) solid: u16,
    pub(crate) particles: Vec<usize>,
    /// Body-frame offsets of the wall particle, its normal, its marker and (ghosts) its face
    /// tangent.
    pub(crate) pos: Vec<Vector<D>>,
    pub(crate) normal: Vec<Vector<D>>,
    pub(crate) marker: Vec<Vector<D>>,
    pub(crate) tangent: Vec<Vector<D>>,
    /// Where the pressure load is integrated (face.rs).
    pub(crate) faces: Vec<face::FaceSample<D>>,
}

/// The moving bodies of a case; the rigid states themselves live in `State::bodies` (they are
/// saved in checkpoints), this holds what set-up fixed.
///
/// The bodies are ordered force-coupled first, then PMS (pms.rs), each group in the case's
/// order ([`body_order`]); `State::bodies` and the loads follow that order.
#[derive(Debug, Clone)]
pub struct Coupling<const D: usize> {
    pub(crate) links: Vec<Link<D>>,
    pub(crate) pms: Vec<pms::PmsLink<D>>,
    /// Every body's surface in its body frame (for `<body>.pvd`), in the bodies' order.
    pub(crate) surfaces: Vec<RawMesh>,
    pub(crate) gravity: Vector<D>,
    /// The fluid's position-update θ, which the bodies' poses follow too
    /// ([`RigidSystem::step_drifting`]).
    pub(crate) theta: f64,
    /// The shapes of the bodies' `contact` supports (collide.rs).
    pub(crate) colliders: Vec<collide::Collider>,
    /// The particle spacing, which sets the touch points' prediction distance.
    pub(crate) d0: f64,
}

impl<const D: usize> Coupling<D> {
    /// The case's bodies at their initial pose, and the coupling that moves their walls; a
    /// PMS body's particles move from `walls` into `fluid`. An error for a PMS body with no
    /// particle.
    pub fn new(
        case: &Case,
        walls: &mut WallSet<D>,
        fluid: &mut FluidSet<D>,
    ) -> Result<(Self, Vec<RigidSystem<D>>), String> {
        let mut links = Vec::new();
        let radius = crate::isph::Params::<D>::from_case(case).radius;
        let mut systems = Vec::new();
        let (force, passive) = body_order(case);
        // PMS particles leave the walls first, so that the force links' indices are final.
        let mut pms = Vec::new();
        let mut pms_systems = Vec::new();
        for (tag, solid) in passive.into_iter().enumerate() {
            let (link, system) = pms::PmsLink::take(case, solid as u16, tag as u16, walls, fluid)?;
            pms.push(link);
            pms_systems.push(system);
        }
        let mut surfaces = Vec::new();
        for solid in force {
            let body = case.bodies[solid]
                .as_ref()
                .expect("body_order lists bodies");
            let system = rigid_system::<D>(&case.walls[solid], body);
            let x0 = system.body.position;
            let particles: Vec<usize> = (0..walls.len())
                .filter(|&k| walls.solid[k] as usize == solid)
                .collect();
            links.push(Link {
                solid: solid as u16,
                faces: face::face_samples(
                    &case.walls[solid],
                    walls,
                    &particles,
                    &x0,
                    case.resolution.d0,
                    radius,
                ),
                pos: particles.iter().map(|&k| walls.pos[k] - x0).collect(),
                normal: particles.iter().map(|&k| walls.normal[k]).collect(),
                marker: particles.iter().map(|&k| walls.marker[k] - x0).collect(),
                tangent: particles.iter().map(|&k| walls.tangent[k]).collect(),
                particles,
            });
            surfaces.push(body_surface(&case.walls[solid], &x0, case.resolution.d0));
            systems.push(system);
        }
        for (link, system) in pms.iter().zip(&pms_systems) {
            let x0 = system.body.position;
            surfaces.push(body_surface(
                &case.walls[link.solid as usize],
                &x0,
                case.resolution.d0,
            ));
        }
        systems.extend(pms_systems);
        let mut gravity = Vector::<D>::zeros();
        gravity[D - 1] = -case.fluid.gravity;
        let solids: Vec<usize> = links
            .iter()
            .map(|l| l.solid as usize)
            .chain(pms.iter().map(|p| p.solid as usize))
            .collect();
        let coupling = Coupling {
            colliders: collide::colliders(case, &solids, &systems),
            d0: case.resolution.d0,
            links,
            pms,
            surfaces,
            gravity,
            theta: case.simulate.position_theta,
        };
        for (link, system) in coupling.links.iter().zip(&systems) {
            place(link, system, walls, None);
        }
        Ok((coupling, systems))
    }

    /// Sets each body's touch points for a step of `dt` from its pose (collide.rs): the
    /// contacts of its `contact` supports with the walls it may touch.
    pub fn find_touches(&self, systems: &mut [RigidSystem<D>], dt: f64) {
        for s in systems.iter_mut() {
            s.touches.clear();
        }
        for c in &self.colliders {
            let s = &mut systems[c.body_index];
            let prediction = c.prediction(&s.body, self.d0, dt);
            let found = c.touches(&s.body, prediction);
            s.touches.extend(found);
        }
    }

    /// The number of force-coupled bodies: the first ones of `State::bodies`.
    pub fn force_bodies(&self) -> usize {
        self.links.len()
    }

    /// (solid, centre of mass) of every body: where `isph::step` evaluates the loads.
    pub fn load_points(&self, systems: &[RigidSystem<D>]) -> Vec<(u16, Vector<D>)> {
        self.links
            .iter()
            .zip(systems)
            .map(|(l, s)| (l.solid, s.body.position))
            .collect()
    }

    /// Each body's pressure load at its current pose, the surface integral of its face
    /// pressure (face.rs) from the wall pressures `p_wall`: (force, moment about the centre of
    /// mass).
    pub fn pressure_loads(
        &self,
        par: &crate::isph::Params<D>,
        systems: &[RigidSystem<D>],
        walls: &WallSet<D>,
        p_wall: &[f64],
    ) -> Vec<(Vector<D>, [f64; 3])> {
        self.links
            .iter()
            .zip(systems)
            .map(|(l, s)| face::surface_load(par, l, s, walls, p_wall))
            .collect()
    }

    /// Each body's surface at its current pose, with its solid index.
    pub fn surfaces(&self, systems: &[RigidSystem<D>]) -> Vec<(u16, RawMesh)> {
        self.solids()
            .zip(&self.surfaces)
            .zip(systems)
            .map(|((solid, surface), s)| (solid, placed(surface, &Placement::of(&s.body))))
            .collect()
    }

    /// The solid index of each body, in order.
    pub fn solids(&self) -> impl Iterator<Item = u16> + '_ {
        self.links
            .iter()
            .map(|l| l.solid)
            .chain(self.pms.iter().map(|p| p.solid))
    }

    /// Advances every body by `dt` under the fluid's `loads` (moments about its centre of
    /// mass), its weight and its supports, and places its walls at the new pose.
    pub fn advance(
        &self,
        systems: &mut [RigidSystem<D>],
        walls: &mut WallSet<D>,
        loads: &[WallForce<D>],
        dt: f64,
    ) {
        for ((link, system), load) in self.links.iter().zip(systems.iter_mut()).zip(loads) {
            system.step_drifting(&Wrench::from(load), &self.gravity, dt, self.theta);
            place(link, system, walls, Some(dt));
        }
    }

    /// Makes every PMS body's particles rigid after a fluid step (pms.rs) and moves the body;
    /// returns the fluid's loads on them, in order.
    pub fn advance_pms(
        &self,
        systems: &mut [RigidSystem<D>],
        fluid: &mut FluidSet<D>,
        pressure_accel: &[Vector<D>],
        dt: f64,
    ) -> Vec<WallForce<D>> {
        let first = self.links.len();
        self.pms
            .iter()
            .zip(systems[first..].iter_mut())
            .map(|(link, s)| link.advance(s, fluid, pressure_accel, &self.gravity, dt, self.theta))
            .collect()
    }
}

/// The solid indices of the case's bodies: (force-coupled, PMS), each in the case's order.
pub fn body_order(case: &Case) -> (Vec<usize>, Vec<usize>) {
    let bodies = || {
        case.bodies
            .iter()
            .enumerate()
            .filter_map(|(k, b)| Some((k, b.as_ref()?)))
    };
    let of = |c: BodyCoupling| {
        bodies()
            .filter(|(_, b)| b.coupling == c)
            .map(|(k, _)| k)
            .collect()
    };
    (of(BodyCoupling::Force), of(BodyCoupling::Pms))
}

/// Puts a body's wall particles, normals and markers at its pose, with its point velocities;
/// with `dt`, the accelerations (v^{n+1} − vⁿ)/Δt of the step just done.
fn place<const D: usize>(
    link: &Link<D>,
    system: &RigidSystem<D>,
    walls: &mut WallSet<D>,
    dt: Option<f64>,
) {
    let pose = Placement::of(&system.body);
    for (k, &w) in link.particles.iter().enumerate() {
        walls.pos[w] = pose.world_point(&link.pos[k]);
        walls.normal[w] = pose.rotation * link.normal[k];
        walls.tangent[w] = pose.rotation * link.tangent[k];
        walls.marker[w] = pose.world_point(&link.marker[k]);
        let v = pose.point_velocity(&link.pos[k]);
        walls.wall_acc[w] = match dt {
            Some(dt) => (v - walls.wall_vel[w]) / dt,
            None => Vector::<D>::zeros(),
        };
        walls.wall_vel[w] = v;
    }
}
