//! Free bodies: angular acceleration τ/I, torque-free rotation, normalised quaternions.

use super::girder::{cuboid, section, DT};
use crate::rigid::{RigidBody, Wrench};
use crate::Vector;
use nalgebra::{UnitQuaternion, Vector3};

/// A 2D section under a force at a point above its centre: the first step gives the
/// accelerations F/m and τ/I (τ_y = r_z F_x); under a constant torque the angle follows the
/// symplectic Euler sum θ_n = α Δt² n(n+1)/2 and so ½αt² to first order in Δt/t.
#[test]
fn off_centre_load_turns_at_torque_over_inertia_2d() {
    let mut body = section(2.0, 0.5, Vector::<2>::zeros());
    let (f, d) = (1.0e4, 0.25);
    let i_y = body.inertia.moments.y;
    body.step(
        &Wrench::at(&Vector::<2>::new(0.0, d), Vector::<2>::new(f, 0.0)),
        DT,
    );
    // Exact up to round-off: one kick of constant values.
    let alpha = body.angular_velocity().y / DT;
    assert!((alpha / (d * f / i_y) - 1.0).abs() < 1e-13, "α = {alpha}");
    assert!((body.velocity.x / DT / (f / body.mass) - 1.0).abs() < 1e-13);
    assert!(body.velocity.y == 0.0 && body.angle() > 0.0);

    let mut body = section(2.0, 0.5, Vector::<2>::zeros());
    let tau = Wrench {
        force: Vector::<2>::zeros(),
        torque: Vector3::new(0.0, 500.0, 0.0),
    };
    let alpha = 500.0 / i_y;
    let n = 300;
    for _ in 0..n {
        body.step(&tau, DT);
    }
    let t = n as f64 * DT;
    let discrete = alpha * DT * DT * (n * (n + 1)) as f64 / 2.0;
    assert!(
        (body.angle() / discrete - 1.0).abs() < 1e-12,
        "{}",
        body.angle()
    );
    // First-order scheme: θ = ½αt²(1 + Δt/t).
    assert!((body.angle() / (0.5 * alpha * t * t) - 1.0 - DT / t).abs() < 1e-12);
    assert!((body.angular_velocity().y - alpha * t).abs() < 1e-12 * alpha * t);
}

/// A 3D box with its principal axes turned away from the body frame: a torque about a
/// principal axis spins it about that axis alone at τ/I_k (no gyroscopic term while ω ∥ L), and
/// a torque about any axis gives ω̇ = I_w⁻¹ τ at rest, checked against the inverse of the
/// world tensor R I Rᵀ computed independently.
#[test]
fn off_centre_load_turns_at_torque_over_inertia_3d() {
    let turned = UnitQuaternion::from_scaled_axis(Vector3::new(0.4, -0.7, 0.2));
    let mut body = cuboid(Vector3::new(2.0, 1.0, 0.5), Vector::<3>::zeros());
    body.orientation = turned;
    let axis = turned * body.inertia.axes * Vector3::z();
    let i_k = body.inertia.moments.z;
    let n = 500;
    for _ in 0..n {
        body.step(
            &Wrench {
                force: Vector::<3>::zeros(),
                torque: axis * 300.0,
            },
            DT,
        );
    }
    let alpha = 300.0 / i_k;
    let omega = body.angular_velocity();
    // Round-off over 500 steps of a 3×3 rotation: 1e-12 relative.
    assert!(
        (omega - axis * alpha * n as f64 * DT).norm() < 1e-12 * omega.norm(),
        "{omega}"
    );
    let theta = alpha * DT * DT * (n * (n + 1)) as f64 / 2.0;
    let exact = UnitQuaternion::from_scaled_axis(axis * theta) * turned;
    assert!(
        body.orientation.angle_to(&exact) < 1e-12,
        "{}",
        body.orientation.angle_to(&exact)
    );

    let mut body = cuboid(Vector3::new(2.0, 1.0, 0.5), Vector::<3>::zeros());
    body.orientation = turned;
    let (r, f) = (
        Vector::<3>::new(0.9, 0.4, 0.25),
        Vector::<3>::new(2.0e3, -1.0e3, 5.0e3),
    );
    let world = {
        let rot = turned.to_rotation_matrix();
        rot.matrix() * body.inertia.tensor() * rot.matrix().transpose()
    };
    let expected = world.try_inverse().unwrap() * body.offset(&r).cross(&f);
    let mut stepped = body.clone();
    stepped.kick(&Wrench::at(&body.offset(&r), f), DT);
    let alpha = stepped.angular_velocity() / DT;
    assert!(
        (alpha - expected).norm() < 1e-12 * expected.norm(),
        "{alpha} vs {expected}"
    );
}

fn spin_of(mut body: RigidBody<3>, omega_body: Vector3<f64>, steps: usize) -> (RigidBody<3>, f64) {
    let omega = body.orientation * omega_body;
    body.set_angular_velocity(&omega);
    let e0 = body.kinetic_energy();
    let mut worst: f64 = 0.0;
    for _ in 0..steps {
        body.step(&Wrench::zero(), DT);
        worst = worst.max((body.kinetic_energy() / e0 - 1.0).abs());
    }
    (body, worst)
}

/// Torque-free spin about a principal axis, 10⁴ steps at 2π rad/s: the rotation is exactly
/// exp(ωt), so the orientation, the angular momentum implied by two successive orientations
/// and the energy stay at round-off (10⁻¹⁰: ~10⁴ steps of ~10⁻¹⁶ errors each, with margin); the
/// quaternion stays at unit norm to a few ulps. Off the axis, an asymmetric box (the girder's
/// 2 × 1 × 0.5 m) tumbling near its stable major axis keeps its energy within 10⁻⁵: the
/// splitting's error is bounded (not drifting) at O((|ω|Δt)²) relative, here (5·10⁻³)².
#[test]
fn torque_free_rotation_conserves_momentum_and_energy_3d() {
    let mut body = cuboid(Vector3::new(2.0, 1.0, 0.5), Vector::<3>::zeros());
    body.orientation = UnitQuaternion::from_scaled_axis(Vector3::new(0.4, -0.7, 0.2));
    let start = body.orientation;
    let w = 2.0 * std::f64::consts::PI;
    let steps = 10_000;
    // The major axis: spin about the intermediate one is unstable (the tennis-racket flip).
    let k = body.inertia.moments.imax();
    let major = body.inertia.axes * Vector3::ith(k, 1.0);
    let (after, energy) = spin_of(body.clone(), major * w, steps);
    assert!(energy < 1e-10, "energy error {energy}");
    let axis = start * major;
    let exact = UnitQuaternion::from_scaled_axis(axis * (w * steps as f64 * DT)) * start;
    assert!(after.orientation.angle_to(&exact) < 1e-10);
    assert!((after.orientation.quaternion().norm() - 1.0).abs() < 1e-15);
    let mut next = after.clone();
    next.step(&Wrench::zero(), DT);
    let turn = (next.orientation * after.orientation.inverse()).scaled_axis() / DT;
    let rot = after.orientation.to_rotation_matrix();
    let l = rot.matrix() * after.inertia.tensor() * rot.matrix().transpose() * turn;
    let l0 = axis * w * body.inertia.moments[k];
    assert!((l - l0).norm() < 1e-10 * l0.norm(), "{l} vs {l0}");

    let (after, energy) = spin_of(body, Vector3::new(0.2, 0.3, 5.0), 20_000);
    assert!(energy < 1e-5, "energy error {energy}");
    assert!((after.orientation.quaternion().norm() - 1.0).abs() < 1e-15);
    println!("asymmetric tumbling, 2·10⁴ steps: max |ΔE/E| = {energy:.2e}");
}

/// Euler's equations with their gyroscopic term: a torque-free symmetric top (I₁ = I₂ ≠ I₃)
/// spinning at ω₃ with a transverse ω⊥ has its body-frame ω⊥ turning about the symmetry axis
/// at Ω = (I₃ − I₁) ω₃ / I₁ (e.g. Goldstein, *Classical Mechanics*, §5.6). Measured over 3 s
/// from the body-frame angular velocity: the splitting is second order, so the phase error
/// after Ωt ≈ 9 rad is O((ω₃Δt)²) relative: 10⁻⁴ is the bound.
#[test]
fn symmetric_top_precesses_at_the_euler_rate() {
    let (i1, i3) = (2.0, 3.0);
    let mut body = RigidBody::<3>::new(
        1.0,
        crate::rigid::Inertia::principal(Vector3::new(i1, i1, i3), UnitQuaternion::identity()),
        Vector::<3>::zeros(),
    );
    let (w3, wp) = (9.0, 0.5);
    body.set_angular_velocity(&Vector3::new(wp, 0.0, w3));
    let rate = (i3 - i1) * w3 / i1;
    let steps = 3000;
    let mut phase = 0.0;
    let mut last = 0.0;
    let mut drift: f64 = 0.0;
    for _ in 0..steps {
        body.step(&Wrench::zero(), DT);
        let w_b = body
            .orientation
            .inverse_transform_vector(&body.angular_velocity());
        let now = w_b.y.atan2(w_b.x);
        let mut d = now - last;
        if d < -std::f64::consts::PI {
            d += 2.0 * std::f64::consts::PI;
        }
        phase += d;
        last = now;
        drift = drift.max((w_b.z - w3).abs() / w3);
    }
    // ω₃ is constant in the exact flow; the split flows exchange it with ω⊥ within a step,
    // by O((|ω|Δt)²) = 10⁻⁴: bounded, not accumulating.
    assert!(drift < 1e-4, "ω₃ drifted by {drift}");
    let measured = phase / (steps as f64 * DT);
    assert!(
        (measured / rate - 1.0).abs() < 1e-4,
        "precession {measured} rad/s vs {rate}"
    );
    println!(
        "symmetric top: precession {measured:.6} rad/s, Euler {rate:.6}, ω₃ within {drift:.1e}"
    );
}

/// A 2D body stays in its plane exactly: after a tumbling drop-like history of torques its
/// quaternion has no x or z part at all.
#[test]
fn planar_rotation_stays_about_y_exactly() {
    let mut body = section(2.0, 0.5, Vector::<2>::zeros());
    for k in 0..2000 {
        let tau = 3.0e3 * ((k as f64) * 0.01).sin();
        body.step(
            &Wrench::at(
                &body.offset(&Vector::<2>::new(1.0, 0.2)),
                Vector::<2>::new(0.0, tau),
            ),
            DT,
        );
    }
    let q = body.orientation.quaternion();
    assert!(
        q.i == 0.0 && q.k == 0.0 && body.angle().abs() > 0.1,
        "{q:?}"
    );
}
