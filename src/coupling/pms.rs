//! The paper's passively moving solid (§5.1; Koshizuka, Nobe & Oka, Int. J. Numer. Meth.
//! Fluids 26 (1998) 751, for MPS): a body filled with particles that the ISPH step solves as
//! fluid of the body's density ρ_s (the variable-density PPE and 1/ρ_s in the corrector,
//! isph::ppe and isph::corrector), after which its particles are made rigid:
//!   T = (1/n) Σ v_k (eq. 17),  ω = I⁻¹ Σ r_k × m v_k (eq. 18),  v_k = T + ω × r_k (eq. 19),
//! with r_k the particle's offset from the body's centroid and I the inertia of the body's own
//! particles about it (Σ m (|r|² 1 − r rᵀ); in 2D I_y = Σ m |r|²), so that the projection is
//! idempotent (DESIGN §2). The body's pose then moves with T and ω like the fluid's positions
//! (the same θ, isph::step), and its particles are placed at their body-frame offsets from it,
//! so the body keeps its shape exactly.
//!
//! The change of momentum the projection gives, M (T − Vⁿ)/Δt − M g and (L − Lⁿ)/Δt, is the
//! fluid's load on the body. It is handed to the same rigid system as a force-coupled body's
//! load, so a PMS body has the same supports (bearings, stoppers, anchors, the ground), which
//! act after the projection; without supports the step reproduces T and ω exactly.

use super::build::rigid_system_with;
use super::mass::BodyMass;
use crate::config::model::Case;
use crate::isph::WallForce;
use crate::particles::{FluidSet, WallSet};
use crate::rigid::frame::{lift, moment, spin};
use crate::rigid::{Inertia, Placement, RigidSystem, Wrench};
use crate::Vector;
use nalgebra::{Matrix3, Vector3};

/// A PMS body's particles, by their ids in the fluid set.
#[derive(Debug, Clone)]
pub(crate) struct PmsLink<const D: usize> {
    pub(crate) solid: u16,
    /// Its `FluidSet::body` tag.
    pub(crate) tag: u16,
    /// The id of its first particle; its particles have the ids first_id … first_id + n − 1.
    pub(crate) first_id: u32,
    /// Body-frame offsets from the centroid, by id − first_id.
    pub(crate) offsets: Vec<Vector<D>>,
    /// m_s = ρ_s d₀^D of each particle.
    pub(crate) particle_mass: f64,
}

/// Mass, centroid and inertia about it of equal point masses m at `pos` (the body's own
/// particles: the inertia eq. 18 needs); None when they cannot turn as a rigid body (fewer
/// than two in 2D, all on one line in 3D: a principal moment is zero).
pub fn particle_mass_properties<const D: usize>(pos: &[Vector<D>], m: f64) -> Option<BodyMass<D>> {
    let n = pos.len() as f64;
    let centre = pos.iter().fold(Vector::<D>::zeros(), |s, x| s + x) / n;
    let mut tensor = Matrix3::<f64>::zeros();
    for x in pos {
        let r = lift(&(x - centre));
        tensor += (Matrix3::identity() * r.norm_squared() - r * r.transpose()) * m;
    }
    let positive = |i: f64| i > 0.0 && i.is_finite();
    let inertia = match D {
        2 => positive(tensor[(1, 1)]).then(|| Inertia::planar(tensor[(1, 1)])),
        _ => nalgebra::SymmetricEigen::new(tensor)
            .eigenvalues
            .iter()
            .all(|&i| positive(i))
            .then(|| Inertia::from_tensor(&tensor)),
    }?;
    Some(BodyMass {
        mass: m * n,
        centre,
        inertia,
    })
}

/// Eqs. 17–18's sums for particles of mass m with velocities v at world offsets r from the
/// centroid: (T = the mean of v, L = Σ r × m v).
fn momenta_of<const D: usize>(
    particles: impl Iterator<Item = (Vector<D>, Vector<D>)>,
    m: f64,
) -> (Vector<D>, Vector3<f64>) {
    let (n, sum, l) = particles.fold(
        (0usize, Vector::<D>::zeros(), Vector3::zeros()),
        |(n, s, l), (r, v)| (n + 1, s + v, l + moment(&r, &(v * m))),
    );
    (sum / n as f64, l)
}

/// Eqs. 17–19 for velocities `vel` at world offsets `r` from the centroid, with the world
/// inverse inertia `i_inv` of the particles: (T, L = Σ r × m v, ω, the rigid velocities).
pub fn project<const D: usize>(
    r: &[Vector<D>],
    vel: &[Vector<D>],
    m: f64,
    i_inv: &Matrix3<f64>,
) -> (Vector<D>, Vector3<f64>, Vector3<f64>, Vec<Vector<D>>) {
    let (t, l) = momenta_of(r.iter().copied().zip(vel.iter().copied()), m);
    let omega = i_inv * l;
    let rigid = r.iter().map(|r| t + spin(&omega, r)).collect();
    (t, l, omega, rigid)
}

impl<const D: usize> PmsLink<D> {
    /// Takes the case's solid `solid`'s (filled) wall particles out of `walls` into `fluid`
    /// as the PMS body `tag`: its rigid system has its particles' mass, centroid and inertia,
    /// the body's initial velocity and its supports.
    pub(crate) fn take(
        case: &Case,
        solid: u16,
        tag: u16,
        walls: &mut WallSet<D>,
        fluid: &mut FluidSet<D>,
    ) -> Result<(Self, RigidSystem<D>), String> {
        let body = case.bodies[solid as usize]
            .as_ref()
            .expect("a PMS link is made for a body");
        let keep: Vec<bool> = walls.solid.iter().map(|&s| s != solid).collect();
        let pos: Vec<Vector<D>> = (0..walls.len())
            .filter(|&k| !keep[k])
            .map(|k| walls.pos[k])
            .collect();
        let particle_mass = body.density * case.resolution.d0.powi(D as i32);
        let props = particle_mass_properties(&pos, particle_mass).ok_or_else(|| {
            format!(
                "walls[{solid}] ({}): a PMS body is its particles, and {} lattice point(s) at \
                 resolution.d0 = {} lie inside it, too few to make a rigid body: reduce \
                 resolution.d0 or use coupling: force",
                case.wall_names[solid as usize],
                pos.len(),
                case.resolution.d0
            )
        })?;
        walls.retain(&keep);
        let centre = props.centre;
        let system = rigid_system_with(&case.walls[solid as usize], body, props);
        let first_id = fluid.id.iter().max().map_or(0, |m| m + 1);
        let pose = Placement::of(&system.body);
        let offsets: Vec<Vector<D>> = pos.iter().map(|x| x - centre).collect();
        for (k, r) in offsets.iter().enumerate() {
            fluid.spawn(
                first_id + k as u32,
                pose.world_point(r),
                pose.point_velocity(r),
                0.0,
                body.density,
            );
            *fluid.body.last_mut().expect("just spawned") = tag;
        }
        let link = PmsLink {
            solid,
            tag,
            first_id,
            offsets,
            particle_mass,
        };
        Ok((link, system))
    }

    /// The body-frame offset of the particle with id `id`.
    fn offset_of(&self, id: u32) -> Vector<D> {
        self.offsets[(id - self.first_id) as usize]
    }

    /// The body's particles, in `fluid`'s order.
    fn members(&self, fluid: &FluidSet<D>) -> Vec<usize> {
        (0..fluid.len())
            .filter(|&i| fluid.body[i] == self.tag)
            .collect()
    }

    /// T and L = Σ r × m v (eqs. 17–18) of the body's particles `members` at their velocities
    /// in `fluid`, r their offsets at the body's pose.
    fn momenta(
        &self,
        system: &RigidSystem<D>,
        fluid: &FluidSet<D>,
        members: &[usize],
    ) -> (Vector<D>, Vector3<f64>) {
        let pose = Placement::of(&system.body);
        momenta_of(
            members
                .iter()
                .map(|&i| (pose.rotation * self.offset_of(fluid.id[i]), fluid.vel[i])),
            self.particle_mass,
        )
    }

    /// After a fluid step: projects the body's particle velocities (eqs. 17–19), advances its
    /// rigid system with the load that implies (supports included) and places its particles.
    /// `pressure_accel` is the step's ∇p/ρ of each fluid particle, for the load's pressure part.
    /// Returns the fluid's load (moment about the centroid).
    pub(crate) fn advance(
        &self,
        system: &mut RigidSystem<D>,
        fluid: &mut FluidSet<D>,
        pressure_accel: &[Vector<D>],
        gravity: &Vector<D>,
        dt: f64,
        theta: f64,
    ) -> WallForce<D> {
        let members = self.members(fluid);
        let (t, l) = self.momenta(system, fluid, &members);
        let b = &system.body;
        let load = Wrench {
            force: (t - b.velocity) * (b.mass / dt) - gravity * b.mass,
            torque: (l - b.angular_momentum) / dt,
        };
        let m = self.particle_mass;
        let pressure = members
            .iter()
            .fold(Vector::<D>::zeros(), |s, &i| s - pressure_accel[i] * m);
        system.step_drifting(&load, gravity, dt, theta);
        let after = Placement::of(&system.body);
        for &i in &members {
            let b = self.offset_of(fluid.id[i]);
            fluid.pos[i] = after.world_point(&b);
            fluid.vel[i] = after.point_velocity(&b);
        }
        WallForce {
            pressure,
            viscous: load.force - pressure,
            moment: load.torque.into(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Eqs. 17–19 with the particles' own inertia: projecting a rigid field changes nothing,
    /// so projecting twice is projecting once (DESIGN §2), in 2D and 3D.
    #[test]
    fn projection_is_idempotent() {
        fn check<const D: usize>() {
            let pos: Vec<Vector<D>> = (0..40)
                .map(|k| Vector::<D>::from_fn(|a, _| ((k * (a + 3)) % 7) as f64 * 0.1 + a as f64))
                .collect();
            let props = particle_mass_properties(&pos, 2.5).unwrap();
            let body = crate::rigid::RigidBody::new(props.mass, props.inertia, props.centre);
            let r: Vec<Vector<D>> = pos.iter().map(|x| x - props.centre).collect();
            let vel: Vec<Vector<D>> = (0..40)
                .map(|k| Vector::<D>::from_fn(|a, _| ((k * 5 + a * 11) % 13) as f64 - 6.0))
                .collect();
            let (t1, l1, w1, v1) = project(&r, &vel, 2.5, &body.inverse_inertia());
            let (t2, l2, w2, v2) = project(&r, &v1, 2.5, &body.inverse_inertia());
            assert!((t1 - t2).norm() < 1e-12, "T {t1} then {t2}");
            assert!((l1 - l2).norm() < 1e-10 * l1.norm(), "L {l1} then {l2}");
            assert!((w1 - w2).norm() < 1e-12 * w1.norm(), "ω {w1} then {w2}");
            for (a, b) in v1.iter().zip(&v2) {
                assert!((a - b).norm() < 1e-11);
            }
            // The projection keeps the momentum of the field it projects.
            let p: Vector<D> = vel.iter().fold(Vector::<D>::zeros(), |s, v| s + v);
            let q: Vector<D> = v1.iter().fold(Vector::<D>::zeros(), |s, v| s + v);
            assert!((p - q).norm() < 1e-11);
        }
        check::<2>();
        check::<3>();
    }
}
