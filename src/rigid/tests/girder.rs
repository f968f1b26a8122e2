//! The test girder: a rectangular section 2 m × 0.5 m of concrete (2500 kg/m³) on two
//! bearings 0.1 m in from its edges, its underside on the bearing plane z = 0; and a runner
//! that loads it with world-fixed forces at body points.

use crate::rigid::{Inertia, RigidBody, RigidSystem, Support, Wrench};
use crate::Vector;
use nalgebra::{Matrix3, Vector3};

pub const WIDTH: f64 = 2.0;
pub const HEIGHT: f64 = 0.5;
pub const DENSITY: f64 = 2500.0;
pub const G: f64 = 9.81;
pub const DT: f64 = 1e-3;
/// Bearings at x = ±BEARING_X from the centre line.
pub const BEARING_X: f64 = 0.9;

pub fn gravity<const D: usize>() -> Vector<D> {
    let mut g = Vector::zeros();
    g[D - 1] = -G;
    g
}

/// A 2D rectangular section (per unit depth) with its centre at `centre`.
pub fn section(width: f64, height: f64, centre: Vector<2>) -> RigidBody<2> {
    let mass = DENSITY * width * height;
    let i_y = mass * (width * width + height * height) / 12.0;
    RigidBody::new(mass, Inertia::planar(i_y), centre)
}

/// A 3D box of edges `size` with its centre at `centre`.
pub fn cuboid(size: Vector3<f64>, centre: Vector<3>) -> RigidBody<3> {
    let mass = DENSITY * size.product();
    let s2 = size.component_mul(&size);
    let i = Vector3::new(s2.y + s2.z, s2.x + s2.z, s2.x + s2.y) * (mass / 12.0);
    RigidBody::new(
        mass,
        Inertia::from_tensor(&Matrix3::from_diagonal(&i)),
        centre,
    )
}

/// The girder section resting on its two bearings (friction `mu`), centre at x = 0.
pub fn girder(mu: f64) -> RigidSystem<2> {
    let body = section(WIDTH, HEIGHT, Vector::<2>::new(0.0, HEIGHT / 2.0));
    let under = |x: f64| Vector::<2>::new(x, -HEIGHT / 2.0);
    let supports = vec![
        Support::bearing("windward", under(-BEARING_X), 0.0, mu),
        Support::bearing("leeward", under(BEARING_X), 0.0, mu),
    ];
    RigidSystem::new(body, supports)
}

/// The weight per unit depth (N/m).
pub fn weight(s: &RigidSystem<2>) -> f64 {
    s.body.mass * G
}

/// World-fixed forces, each at a body-frame point.
pub type Loads<const D: usize> = Vec<(Vector<D>, Vector<D>)>;

/// The wrench of `loads` on the body as it is now.
pub fn wrench<const D: usize>(body: &RigidBody<D>, loads: &Loads<D>) -> Wrench<D> {
    let mut w = Wrench::zero();
    for (point, force) in loads {
        w += Wrench::at(&body.offset(point), *force);
    }
    w
}

/// How the solves of a run went: the most sweeps a step took and the largest residual.
#[derive(Debug, Default, Clone, Copy)]
pub struct Solves {
    pub sweeps: u32,
    pub residual: f64,
}

/// Steps `s` for `seconds` under `loads` and gravity; `watch` sees the system after each step.
/// Tests whose bounds rest on converged solves (sticking, holding) check `residual`: they
/// reach the solver's 10⁻¹² m/s.
pub fn run<const D: usize>(
    s: &mut RigidSystem<D>,
    loads: &Loads<D>,
    seconds: f64,
    mut watch: impl FnMut(&RigidSystem<D>),
) -> Solves {
    let steps = (seconds / DT).round() as usize;
    let mut solves = Solves::default();
    for _ in 0..steps {
        let w = wrench(&s.body, loads);
        let report = s.step(&w, &gravity(), DT).solve;
        solves.sweeps = solves.sweeps.max(report.iterations);
        solves.residual = solves.residual.max(report.residual);
        watch(s);
    }
    solves
}
