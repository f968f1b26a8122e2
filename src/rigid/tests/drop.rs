//! A body dropped on the ground plane comes to rest on it: the ground is the bearings'
//! one-sided contact, at the body's corners.

use super::girder::{cuboid, gravity, run, section, Loads, DT, HEIGHT, WIDTH};
use crate::rigid::{RigidBody, RigidSystem, Support};
use crate::Vector;
use nalgebra::{UnitQuaternion, Vector3};

/// What a drop did: the largest penetration and the bound it must stay within, the largest
/// energy rise over the start, and the final speeds.
struct Drop<const D: usize> {
    body: RigidBody<D>,
    penetration: f64,
    bound: f64,
    energy_rise: f64,
    speed: f64,
    spin: f64,
    /// The most sweeps a step's solve took.
    sweeps: u32,
}

/// Drops `body` with contacts at `corners` on the ground z = 0 (μ = 0.5) for `seconds`.
///
/// Penetration bound: speculative contacts land points exactly on the plane along their
/// velocity at the start of the step; the rotation within a step moves a corner at arm r off
/// that line by ≤ ½ r ω² Δt², and the Baumgarte term removes a fraction β = 0.2 of a
/// penetration a step, so it stays below r ω² Δt² / (2β); twice that is the bound. Energy:
/// symplectic Euler loses ½ m g² Δt² a step in free fall, impacts are inelastic: no gain
/// beyond round-off of the energy (10⁻¹²).
fn drop<const D: usize>(body: RigidBody<D>, corners: &[Vector<D>], seconds: f64) -> Drop<D> {
    let supports = corners
        .iter()
        .map(|c| Support::bearing("ground", *c, 0.0, 0.5))
        .collect();
    let mut s = RigidSystem::new(body, supports);
    let e0 = s.energy(&gravity());
    let arm = corners.iter().map(|c| c.norm()).fold(0.0, f64::max);
    let mut d = Drop {
        body: s.body.clone(),
        penetration: 0.0,
        bound: 0.0,
        energy_rise: f64::NEG_INFINITY,
        speed: 0.0,
        spin: 0.0,
        sweeps: 0,
    };
    let mut omega_max: f64 = 0.0;
    d.sweeps = run(&mut s, &Loads::new(), seconds, |s| {
        let lowest = corners
            .iter()
            .map(|c| s.body.world_point(c)[D - 1])
            .fold(f64::INFINITY, f64::min);
        d.penetration = d.penetration.max(-lowest);
        d.energy_rise = d.energy_rise.max(s.energy(&gravity()) - e0);
        omega_max = omega_max.max(s.body.angular_velocity().norm());
    })
    .sweeps;
    d.bound = 2.0 * arm * omega_max * omega_max * DT * DT / (2.0 * s.settings.baumgarte);
    assert!(
        d.energy_rise < 1e-12 * e0.abs(),
        "energy rose by {}",
        d.energy_rise
    );
    d.speed = s.body.velocity.norm();
    d.spin = s.body.angular_velocity().norm();
    d.body = s.body;
    d
}

/// Rest: after the bounces die the body must be still to the solve's tolerance (10⁻⁹ m/s and
/// rad/s: stuck contacts leave ~10⁻¹² m/s).
fn assert_rests<const D: usize>(d: &Drop<D>) {
    assert!(
        d.penetration <= d.bound,
        "penetration {} > {}",
        d.penetration,
        d.bound
    );
    assert!(
        d.speed < 1e-9 && d.spin < 1e-9,
        "still moving: {} m/s, {} rad/s",
        d.speed,
        d.spin
    );
}

/// The girder section dropped from 0.5 m, tilted by 20°: it lands on a corner, turns onto its
/// face and rests there, its centre at half its height.
#[test]
fn section_dropped_on_the_ground_comes_to_rest() {
    let mut body = section(WIDTH, HEIGHT, Vector::<2>::new(0.3, 1.0));
    body.orientation = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 20f64.to_radians());
    let (hw, hh) = (WIDTH / 2.0, HEIGHT / 2.0);
    let corners = [(-hw, -hh), (hw, -hh), (hw, hh), (-hw, hh)].map(|(x, z)| Vector::<2>::new(x, z));
    let d = drop(body, &corners, 3.0);
    assert_rests(&d);
    let rest = &d.body;
    // On its face: the angle is a multiple of 90° and the centre at the half height (within
    // the penetration bound).
    let quarter = rest.angle() / std::f64::consts::FRAC_PI_2;
    assert!(
        (quarter - quarter.round()).abs() < 1e-6,
        "angle {}",
        rest.angle()
    );
    assert!(
        (rest.position.y - hh).abs() <= d.bound + 1e-12,
        "centre at {}",
        rest.position.y
    );
    println!(
        "2D drop: penetration {:.1e} m (bound {:.1e}), energy rise {:.1e} J/m, rests at {:.2}°, ≤ {} sweeps a step",
        d.penetration,
        d.bound,
        d.energy_rise,
        rest.angle().to_degrees(),
        d.sweeps
    );
}

/// A 2 × 1 × 0.5 m box dropped from 1 m, tilted about two axes, with contacts at its eight
/// corners: it comes to rest.
#[test]
fn box_dropped_on_the_ground_comes_to_rest_3d() {
    let size = Vector3::new(2.0, 1.0, 0.5);
    let mut body = cuboid(size, Vector::<3>::new(0.0, 0.0, 1.0));
    body.orientation = UnitQuaternion::from_euler_angles(0.3, 0.2, 0.5);
    let mut corners = Vec::new();
    for sx in [-0.5, 0.5] {
        for sy in [-0.5, 0.5] {
            for sz in [-0.5, 0.5] {
                corners.push(Vector::<3>::new(sx * size.x, sy * size.y, sz * size.z));
            }
        }
    }
    let d = drop(body, &corners, 4.0);
    assert_rests(&d);
    println!(
        "3D drop: penetration {:.1e} m (bound {:.1e})",
        d.penetration, d.bound
    );
}
