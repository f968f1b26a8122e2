//! Contact of a moving body with fixed walls (issue 6: the girder against piers, abutments and
//! the bed), the geometry of a `contact` support: before each fluid step the body's surface at
//! its pose is tested against each wall it may touch with parry3d's contact manifolds, and
//! every manifold point closer than the step's prediction distance becomes a one-sided contact
//! of the rigid solver for that step ([`crate::rigid::Touch`]): the body-frame point may not
//! cross the wall's tangent plane there. A point still apart is a speculative contact (it may
//! close its gap in the step, no more), so a body falling onto a pier stops on its face
//! instead of being pushed out after it went in.
//!
//! Shapes: a box is a cuboid; a mesh is its triangle mesh (3D), or its section's outline
//! extruded across y (2D, where a body lives in the x–z plane; a fixed wall's band is wider in
//! y than the body's, so that the contacts lie on the section's edges and their normals in the
//! x–z plane).

use super::surface::band;
use crate::config::model::{BodySupportKind, Case, Solid};
use crate::geometry::stl::RawMesh;
use crate::rigid::frame::{lift, project};
use crate::rigid::{Plane, RigidBody, RigidSystem, SupportKind, Touch};
use crate::Vector;
use parry3d_f64::math::{Pose3, Rot3, Vector as V3};
use parry3d_f64::query::{ContactManifold, DefaultQueryDispatcher, PersistentQueryDispatcher};
use parry3d_f64::shape::SharedShape;

/// The half width in y of a fixed wall's band in 2D, in units of the body's (d₀/2).
const FIXED_BAND: f64 = 4.0;

/// A contact normal of a 2D case must lie in the x–z plane: a normal whose in-plane part is
/// shorter than this comes from the extrusion (an end of a band), not from the section.
const IN_PLANE: f64 = 0.5;

/// The shapes of one `contact` support: the body's surface in its body frame and the fixed
/// walls it may touch, in the world.
#[derive(Clone)]
pub(crate) struct Collider {
    /// Index of the body in `State::bodies`.
    pub(crate) body_index: usize,
    /// Index of the touch support in its body's supports.
    pub(crate) support: usize,
    /// The body's surface and its pose in the body frame (origin at the centre of mass).
    body: (SharedShape, Pose3),
    /// The largest distance of the body's surface from its centre of mass (m).
    reach: f64,
    /// The fixed walls it may touch, with their world poses.
    fixed: Vec<(SharedShape, Pose3)>,
}

/// The colliders of every `contact` support of the case's bodies; `solids[k]` is the wall of
/// `systems[k]` (the order of `State::bodies`).
pub(crate) fn colliders<const D: usize>(
    case: &Case,
    solids: &[usize],
    systems: &[RigidSystem<D>],
) -> Vec<Collider> {
    let mut out = Vec::new();
    for (k, (&solid, system)) in solids.iter().zip(systems).enumerate() {
        let body = case.bodies[solid].as_ref().expect("a moving body's wall");
        for support in &body.supports {
            let BodySupportKind::Contact { with, .. } = &support.kind else {
                continue;
            };
            let index = system
                .supports
                .iter()
                .position(|s| s.name == support.name && matches!(s.kind, SupportKind::Touch { .. }))
                .expect("coupling::build makes a touch support of each contact");
            let walls: Vec<&Solid> = with.iter().map(|&w| &case.walls[w]).collect();
            let x0 = system.body.position;
            let d0 = case.resolution.d0;
            out.push(Collider::new(
                (k, index),
                &case.walls[solid],
                &x0,
                &walls,
                d0,
            ));
        }
    }
    out
}

impl std::fmt::Debug for Collider {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "Collider(support {}, {} walls)",
            self.support,
            self.fixed.len()
        )
    }
}

fn v3(p: &[f64; 3]) -> V3 {
    V3::new(p[0], p[1], p[2])
}

fn to_v3(v: &nalgebra::Vector3<f64>) -> V3 {
    V3::new(v.x, v.y, v.z)
}

fn from_v3(v: V3) -> nalgebra::Vector3<f64> {
    nalgebra::Vector3::new(v.x, v.y, v.z)
}

fn trimesh(mesh: &RawMesh) -> SharedShape {
    SharedShape::trimesh(mesh.vertices.iter().map(v3).collect(), mesh.faces.clone())
        .expect("a validated wall mesh makes a triangle mesh")
}

/// The shape of `solid` with its pose relative to the frame whose origin is the world point
/// `origin` (the body's centre of mass, or zero for a fixed wall); `half_y` is its half width
/// across the plane of a 2D case.
fn shape<const D: usize>(solid: &Solid, origin: &Vector<D>, half_y: f64) -> (SharedShape, Pose3) {
    match solid {
        Solid::Box { min, max } => {
            let lo = lift(&Vector::<D>::from_column_slice(min));
            let hi = lift(&Vector::<D>::from_column_slice(max));
            let mut half = (hi - lo) * 0.5;
            if D == 2 {
                half.y = half_y;
            }
            let centre = (lo + hi) * 0.5 - lift(origin);
            let cuboid = SharedShape::cuboid(half.x, half.y, half.z);
            (cuboid, Pose3::from_translation(to_v3(&centre)))
        }
        Solid::Mesh(wall) => {
            let mesh = match D {
                2 => band(solid, origin, half_y),
                _ => {
                    let o = lift(origin);
                    RawMesh {
                        vertices: wall
                            .geometry
                            .solid
                            .mesh
                            .vertices
                            .iter()
                            .map(|v| [v[0] - o.x, v[1] - o.y, v[2] - o.z])
                            .collect(),
                        faces: wall.geometry.solid.mesh.faces.clone(),
                    }
                }
            };
            (trimesh(&mesh), Pose3::IDENTITY)
        }
        Solid::Tank { .. } | Solid::Plane { .. } => {
            unreachable!("config::body admits contact with boxes and meshes only")
        }
    }
}

/// The world pose of a body's frame.
fn pose<const D: usize>(body: &RigidBody<D>) -> Pose3 {
    let q = body.orientation.quaternion();
    Pose3::from_parts(
        to_v3(&lift(&body.position)),
        Rot3::from_xyzw(q.i, q.j, q.k, q.w),
    )
}

impl Collider {
    /// Touch support `support` = (body index, support index) of the body on `solid` (centre of
    /// mass `x0` at set-up) against the fixed walls `walls`; `d0` sets the 2D bands' width.
    pub(crate) fn new<const D: usize>(
        (body_index, support): (usize, usize),
        solid: &Solid,
        x0: &Vector<D>,
        walls: &[&Solid],
        d0: f64,
    ) -> Self {
        let half = 0.5 * d0;
        let reach = super::body_surface(solid, x0, d0)
            .vertices
            .iter()
            .map(|v| from_v3(v3(v)).norm())
            .fold(0.0, f64::max);
        Collider {
            body_index,
            support,
            body: shape(solid, x0, half),
            reach,
            fixed: walls
                .iter()
                .map(|w| shape(w, &Vector::<D>::zeros(), FIXED_BAND * half))
                .collect(),
        }
    }

    /// How close a point must come to a wall to be a contact of a step of `dt`: d₀/2 plus twice
    /// the distance the body's fastest point can travel in it (|V| + |ω| reach) dt.
    pub(crate) fn prediction<const D: usize>(&self, body: &RigidBody<D>, d0: f64, dt: f64) -> f64 {
        let speed = body.velocity.norm() + body.angular_velocity().norm() * self.reach;
        0.5 * d0 + 2.0 * speed * dt
    }

    /// The step's contact points of the body at its pose: every manifold point closer than
    /// `prediction` (m) to a fixed wall.
    pub(crate) fn touches<const D: usize>(
        &self,
        body: &RigidBody<D>,
        prediction: f64,
    ) -> Vec<Touch<D>> {
        let pose_b = pose(body) * self.body.1;
        let mut out = Vec::new();
        for (shape, pose_f) in &self.fixed {
            let pos12 = pose_f.inv_mul(&pose_b);
            let mut manifolds: Vec<ContactManifold<(), ()>> = Vec::new();
            let mut workspace = None;
            DefaultQueryDispatcher
                .contact_manifolds(
                    &pos12,
                    shape.as_ref(),
                    self.body.0.as_ref(),
                    prediction,
                    &mut manifolds,
                    &mut workspace,
                )
                .expect("parry3d supports cuboid and triangle-mesh pairs");
            for m in &manifolds {
                let sub1 = m.subshape_pos1().copied().unwrap_or(Pose3::IDENTITY);
                let sub2 = m.subshape_pos2().copied().unwrap_or(Pose3::IDENTITY);
                let n3 = from_v3(pose_f.rotation * (sub1.rotation * m.local_n1));
                let n = project::<D>(&n3);
                if n.norm() < IN_PLANE {
                    continue;
                }
                for c in m.points.iter().filter(|c| c.dist <= prediction) {
                    let on_wall = from_v3(pose_f.transform_point(sub1.transform_point(c.local_p1)));
                    let on_body = from_v3(
                        self.body
                            .1
                            .transform_point(sub2.transform_point(c.local_p2)),
                    );
                    out.push(Touch {
                        support: self.support,
                        point: project(&on_body),
                        plane: Plane::new(n, &project(&on_wall)),
                    });
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests;
