//! A case's `walls[i].body` as a rigid system: the body at its centre of mass with the mass
//! and inertia of its solid, its initial velocity, and its supports (support points are given
//! as world points at the start and kept as body-frame offsets from the centre of mass).

use super::mass::{body_mass, outline, BodyMass};
use crate::config::model::{Body, BodySupportKind, Solid};
use crate::rigid::{Plane, RigidBody, RigidSystem, Support};
use crate::Vector;
use nalgebra::Vector3;

pub fn rigid_system<const D: usize>(solid: &Solid, body: &Body) -> RigidSystem<D> {
    rigid_system_with(solid, body, body_mass::<D>(solid, body.density))
}

/// [`rigid_system`] with the mass properties `m` (a PMS body's come from its particles).
pub fn rigid_system_with<const D: usize>(
    solid: &Solid,
    body: &Body,
    m: BodyMass<D>,
) -> RigidSystem<D> {
    let v = |c: &[f64]| Vector::<D>::from_iterator(c.iter().copied());
    let x0 = m.centre;
    let mut rigid = RigidBody::new(m.mass, m.inertia, x0);
    rigid.velocity = v(&body.velocity);
    rigid.set_angular_velocity(&Vector3::from(body.angular_velocity));
    let mut supports = Vec::new();
    for s in &body.supports {
        let name = s.name.as_str();
        match &s.kind {
            BodySupportKind::Bearing {
                at,
                mu,
                seat_half_length,
            } => {
                let at = v(at);
                let bearing = Support::bearing(name, at - x0, at[D - 1], *mu);
                supports.push(match seat_half_length {
                    Some(half) => bearing.with_seat(at, *half),
                    None => bearing,
                });
            }
            BodySupportKind::Stopper { at, facing, mu } => {
                let at = v(at);
                supports.push(Support::stopper(name, at - x0, at[0], *facing, *mu));
            }
            BodySupportKind::Anchor { at, capacity } => {
                let at = v(at);
                supports.push(Support::anchor(name, at - x0, at, *capacity));
            }
            BodySupportKind::Contact { mu, .. } => supports.push(Support::touch(name, *mu)),
            BodySupportKind::Ground { height, mu } => {
                for (k, corner) in outline::<D>(solid).into_iter().enumerate() {
                    supports.push(Support::contact(
                        &format!("{name}_{k}"),
                        corner - x0,
                        Plane::horizontal(*height),
                        *mu,
                    ));
                }
            }
        }
    }
    RigidSystem::new(rigid, supports)
}
