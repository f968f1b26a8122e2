//! A body meeting a fixed wall, without fluid: it lands on the wall's face and rests there with
//! the reaction equal to its weight, a tilted one comes down flat, and friction holds it up to
//! μ m g.

use super::*;
use crate::coupling::body_mass;
use crate::rigid::{Support, Wrench};
use nalgebra::{UnitQuaternion, Vector3};

const DT: f64 = 1e-3;
const D0: f64 = 0.02;
const MU: f64 = 0.5;

fn solid(min: &[f64], max: &[f64]) -> Solid {
    Solid::Box {
        min: min.to_vec(),
        max: max.to_vec(),
    }
}

/// A box body of density 2000 on a touch support against `pier`, with the collider.
fn body_over<const D: usize>(body: &Solid, pier: &Solid) -> (RigidSystem<D>, Collider) {
    let m = body_mass::<D>(body, 2000.0);
    let system = RigidSystem::new(
        RigidBody::new(m.mass, m.inertia, m.centre),
        vec![Support::touch("pier", MU)],
    );
    let collider = Collider::new((0, 0), body, &m.centre, &[pier], D0);
    (system, collider)
}

fn gravity<const D: usize>() -> Vector<D> {
    let mut g = Vector::<D>::zeros();
    g[D - 1] = -9.81;
    g
}

/// Steps the body under gravity and `push` for `time`, finding its touch points each step.
fn run<const D: usize>(s: &mut RigidSystem<D>, c: &Collider, push: &Wrench<D>, time: f64) {
    for _ in 0..(time / DT).round() as usize {
        let prediction = c.prediction(&s.body, D0, DT);
        s.touches = c.touches(&s.body, prediction);
        s.step(push, &gravity(), DT);
    }
}

/// Dropped from 0.1 m, the 1 × 0.4 box lands on the pier's top (z = 1) and rests: its centre
/// at z = 1.2 to 10⁻⁶ m, still, level, the contact carrying its weight to 10⁻⁶.
fn lands_and_rests<const D: usize>(body: Solid, pier: Solid) {
    let (mut s, c) = body_over::<D>(&body, &pier);
    run(&mut s, &c, &Wrench::zero(), 1.0);
    let b = &s.body;
    let w = b.mass * 9.81;
    println!(
        "{D}D: z {:.9}, v {:.1e}, reaction {:?} / {w:.3}, {} points",
        b.position[D - 1],
        b.velocity.norm(),
        s.supports[0].force.as_slice(),
        s.touches.len()
    );
    assert!((b.position[D - 1] - 1.2).abs() < 1e-6, "{}", b.position);
    assert!(b.velocity.norm() < 1e-6, "{}", b.velocity);
    assert!(b.angular_velocity().norm() < 1e-6);
    assert!((s.supports[0].force[D - 1] / w - 1.0).abs() < 1e-6);
    let f = s.supports[0].force;
    assert!((0..D - 1).all(|k| f[k].abs() < 1e-6 * w), "{f}");
}

#[test]
fn a_box_dropped_on_a_pier_rests_on_its_top_2d() {
    lands_and_rests::<2>(
        solid(&[0.0, 1.1], &[1.0, 1.5]),
        solid(&[-1.0, 0.0], &[2.0, 1.0]),
    );
}

#[test]
fn a_box_dropped_on_a_pier_rests_on_its_top_3d() {
    lands_and_rests::<3>(
        solid(&[0.0, 0.0, 1.1], &[1.0, 0.5, 1.5]),
        solid(&[-1.0, -1.0, 0.0], &[2.0, 1.5, 1.0]),
    );
}

/// Tilted 0.2 rad, the box lands on one corner, turns and comes to rest flat on the pier.
#[test]
fn a_tilted_box_comes_down_flat() {
    let (mut s, c) = body_over::<2>(
        &solid(&[0.0, 1.2], &[1.0, 1.6]),
        &solid(&[-1.0, 0.0], &[2.0, 1.0]),
    );
    s.body.orientation = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 0.2);
    run(&mut s, &c, &Wrench::zero(), 2.0);
    let b = &s.body;
    println!("angle {:.2e}, z {:.6}", b.angle(), b.position[1]);
    assert!(b.angle().abs() < 1e-6, "angle {}", b.angle());
    assert!((b.position[1] - 1.2).abs() < 1e-6, "{}", b.position);
}

/// Pushed sideways at 0.98 μ m g the box stays on the pier; at 1.02 μ m g it slides with
/// the acceleration (F − μ m g)/m (Coulomb friction at the touch points, as at a bearing).
#[test]
fn friction_on_a_pier_holds_to_mu_times_the_weight() {
    for (ratio, slides) in [(0.98, false), (1.02, true)] {
        let (mut s, c) = body_over::<2>(
            &solid(&[0.0, 1.0], &[1.0, 1.4]),
            &solid(&[-1.0, 0.0], &[4.0, 1.0]),
        );
        let w = s.body.mass * 9.81;
        let push = Wrench::at(&Vector::<2>::zeros(), Vector::<2>::new(ratio * MU * w, 0.0));
        let x0 = s.body.position[0];
        run(&mut s, &c, &Wrench::zero(), 0.1);
        let settled = s.body.position[0];
        run(&mut s, &c, &push, 0.5);
        let moved = s.body.position[0] - settled;
        // s = a t²/2 with a = (ratio − 1) μ g over t = 0.5 s.
        let expected = 0.5 * (ratio - 1.0) * MU * 9.81 * 0.5 * 0.5;
        println!("{ratio} μW: moved {moved:.3e} m (expected {expected:.3e})");
        assert!((settled - x0).abs() < 1e-9, "settled at {settled}");
        if slides {
            assert!((moved / expected - 1.0).abs() < 0.02, "{moved}");
        } else {
            assert!(moved.abs() < 1e-9, "{moved}");
        }
    }
}

/// The real girder's triangle mesh (3D, 12.2 m long) dropped 0.1 m onto two pier caps under
/// its bearing lines (x = ±3.15 m): it lands level on both and rests with its centre 0.1 m
/// lower to 10⁻⁶ m, the caps carrying its weight to 10⁻⁶ and no sideways force.
#[test]
fn the_real_girder_mesh_lands_level_on_two_pier_caps() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let case =
        crate::config::load_case(&root.join("cases/girder_real_voxelize_3d.yaml"), &[]).unwrap();
    let girder = &case.walls[0];
    let caps = [
        solid(&[-3.65, -7.0, -2.0], &[-2.65, 7.0, -0.1]),
        solid(&[2.65, -7.0, -2.0], &[3.65, 7.0, -0.1]),
    ];
    let m = body_mass::<3>(girder, 2500.0);
    let mut s = RigidSystem::new(
        RigidBody::new(m.mass, m.inertia, m.centre),
        vec![Support::touch("caps", MU)],
    );
    let c = Collider::new((0, 0), girder, &m.centre, &[&caps[0], &caps[1]], D0);
    run(&mut s, &c, &Wrench::zero(), 1.0);
    let b = &s.body;
    let w = b.mass * 9.81;
    let f = s.supports[0].force;
    println!(
        "girder: z {:.9} (from {:.9}), tilt {:.1e} rad, reaction {:?} / {w:.1}, {} points",
        b.position.z,
        m.centre.z,
        b.orientation.angle(),
        f.as_slice(),
        s.touches.len()
    );
    assert!(
        (b.position.z - (m.centre.z - 0.1)).abs() < 1e-6,
        "{}",
        b.position
    );
    assert!(b.orientation.angle() < 1e-6);
    assert!(b.velocity.norm() < 1e-6, "{}", b.velocity);
    assert!((f.z / w - 1.0).abs() < 1e-6, "{f}");
    assert!(f.x.abs().max(f.y.abs()) < 1e-6 * w, "{f}");
}

/// A fixed wall that is a mesh: a 1 m box dropped 0.1 m onto the real girder's deck (its top at
/// z = 1.6 m), in 3D on the triangle mesh and in 2D on the section's band (girder_still_2d's
/// girder, the deck at z = 11.6 m), rests on it: its centre 0.2 m above the deck to 10⁻⁶ m,
/// level and still, the reaction its weight to 10⁻⁶.
#[test]
fn a_box_dropped_on_the_girder_mesh_rests_on_its_deck() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let load = |name: &str| crate::config::load_case(&root.join("cases").join(name), &[]).unwrap();
    let case3 = load("girder_real_voxelize_3d.yaml");
    let (mut s, c) = body_over::<3>(
        &solid(&[-0.5, -0.5, 1.7], &[0.5, 0.5, 2.1]),
        &case3.walls[0],
    );
    run(&mut s, &c, &Wrench::zero(), 1.0);
    let w3 = s.body.mass * 9.81;
    let (z3, f3) = (s.body.position.z, s.supports[0].force);
    assert!((z3 - 1.8).abs() < 1e-6, "3D: z {z3}");
    assert!(s.body.orientation.angle() < 1e-6 && s.body.velocity.norm() < 1e-6);
    assert!((f3.z / w3 - 1.0).abs() < 1e-6, "3D: {f3}");
    let case2 = load("girder_still_2d.yaml");
    let (mut s, c) = body_over::<2>(&solid(&[79.5, 11.7], &[80.5, 12.1]), &case2.walls[1]);
    run(&mut s, &c, &Wrench::zero(), 1.0);
    let w = s.body.mass * 9.81;
    let (z2, f2) = (s.body.position[1], s.supports[0].force);
    println!(
        "3D: z {z3:.9}, reaction {:.9} W; 2D: z {z2:.9}, reaction {:.9} W",
        f3.z / w3,
        f2[1] / w
    );
    assert!((z2 - 11.8).abs() < 1e-6, "2D: z {z2}");
    assert!(s.body.angle().abs() < 1e-6 && s.body.velocity.norm() < 1e-6);
    assert!((f2[1] / w - 1.0).abs() < 1e-6, "2D: {f2}");
}
