//! Coulomb friction of the bearings: a girder under a steady horizontal force F and lift F_L
//! stays put while F < μ(W − F_L) and slides above.

use super::girder::{cuboid, girder, run, weight, Loads, DT, G, HEIGHT};
use crate::rigid::{RigidSystem, Support};
use crate::Vector;
use nalgebra::Vector3;

const MU: f64 = 0.6;

/// Horizontal displacement of the 2D girder after `seconds` under F (at its centre, where the
/// fluid's resultant would act on a symmetric section) and the lift F_L.
fn slide_2d(f: f64, lift: f64, seconds: f64) -> f64 {
    let mut s = girder(MU);
    let loads: Loads<2> = vec![(Vector::<2>::zeros(), Vector::<2>::new(f, lift))];
    let solves = run(&mut s, &loads, seconds, |_| {});
    assert!(solves.residual <= s.settings.tolerance, "{solves:?}");
    s.body.position.x
}

/// Below the threshold the bearings stick: the solve removes the tangential velocity to its
/// tolerance (10⁻¹² m/s a step), so 2000 steps may drift by ~10⁻¹² m; 10⁻⁹ m is the bound.
/// Above it, the girder slides at a = (F − μN)/m, and the symplectic Euler displacement of a
/// constant acceleration is a Δt² n(n+1)/2 exactly: matched to 10⁻⁶ (the solve's tolerance
/// over the ~10⁻² m/s of the step's velocity change).
#[test]
fn girder_sticks_below_and_slides_above_mu_times_net_weight() {
    let w = weight(&girder(MU));
    let lift = 0.3 * w;
    let threshold = MU * (w - lift);
    let stuck = slide_2d(0.98 * threshold, lift, 2.0);
    assert!(stuck.abs() < 1e-9, "slid {stuck} m below the threshold");
    let slid = slide_2d(1.02 * threshold, lift, 2.0);
    let mass = girder(MU).body.mass;
    let a = 0.02 * threshold / mass;
    let n = 2000.0;
    let expected = a * DT * DT * n * (n + 1.0) / 2.0;
    assert!(
        (slid / expected - 1.0).abs() < 1e-6,
        "slid {slid} m, expected {expected}"
    );
    println!("F = 0.98 μ(W − F_L): {stuck:.1e} m in 2 s; 1.02: {slid:.4} m ({expected:.4} m)");
}

/// Bisection on F/μ(W − F_L) with 1 s runs: "slides" is a displacement above 10⁻⁶ m, which a
/// sliding girder passes at F − μN ≥ 2·10⁻⁶ m/(1 s)² · m, i.e. 10⁻⁶ of the threshold; 14
/// halvings of [0.5, 1.5] locate it to 6·10⁻⁵. The brief asks for 2 %.
#[test]
fn friction_threshold_located_by_bisection() {
    let w = weight(&girder(MU));
    for lift_share in [0.0, 0.5] {
        let lift = lift_share * w;
        let threshold = MU * (w - lift);
        let (mut lo, mut hi) = (0.5, 1.5);
        for _ in 0..14 {
            let mid = 0.5 * (lo + hi);
            if slide_2d(mid * threshold, lift, 1.0).abs() > 1e-6 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        let found = 0.5 * (lo + hi);
        println!("F_L = {lift_share} W: threshold at {found:.5} μ(W − F_L)");
        assert!(
            (found - 1.0).abs() < 1e-3,
            "threshold at {found} μ(W − F_L)"
        );
    }
}

/// In 3D the friction cone is isotropic: a box girder on four bearings, pushed along a
/// diagonal of the horizontal plane, sticks at 0.98 μ(W − F_L) and slides at 1.02, in the
/// direction of the push and by the analytic distance (to the solver's tolerance, as in 2D).
#[test]
fn friction_cone_is_isotropic_3d() {
    let size = Vector3::new(2.0, 3.0, HEIGHT);
    let run_at = |ratio: f64| {
        let body = cuboid(size, Vector::<3>::new(0.0, 0.0, HEIGHT / 2.0));
        let w = body.mass * G;
        let corner = |x: f64, y: f64| Vector::<3>::new(x * 0.9, y * 1.4, -HEIGHT / 2.0);
        let supports = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
            .iter()
            .map(|&(x, y)| Support::bearing("bearing", corner(x, y), 0.0, MU))
            .collect();
        let mut s = RigidSystem::new(body, supports);
        let lift = 0.3 * w;
        let along = Vector::<3>::new(1.0, 2.0, 0.0).normalize();
        let f = ratio * MU * (w - lift);
        let loads: Loads<3> = vec![(Vector::<3>::zeros(), along * f + Vector::<3>::z() * lift)];
        let solves = run(&mut s, &loads, 1.0, |_| {});
        assert!(solves.residual <= s.settings.tolerance, "{solves:?}");
        let moved = s.body.position - Vector::<3>::new(0.0, 0.0, HEIGHT / 2.0);
        (moved, along)
    };
    let (stuck, _) = run_at(0.98);
    assert!(stuck.norm() < 1e-9, "moved {stuck}");
    let (slid, along) = run_at(1.02);
    let a = 0.02 * MU * (1.0 - 0.3) * G;
    let expected = a * DT * DT * 1000.0 * 1001.0 / 2.0;
    assert!(
        (slid.norm() / expected - 1.0).abs() < 1e-6,
        "moved {slid}, expected {expected}"
    );
    let off = 1.0 - slid.normalize().dot(&along);
    assert!(off < 1e-9, "slid along {slid}");
    println!(
        "3D, 1.02 μ(W − F_L): slid {:.5} m ({expected:.5}), off the push by {off:.1e}",
        slid.norm()
    );
}

/// A bearing seat of finite length: pushed at 1.5 μW the girder slides on its bearings until
/// their points leave their seats (0.3 m), then falls; until then it stays at its height (to
/// the solve's tolerance).
#[test]
fn girder_sliding_off_its_seats_falls() {
    let mut s = girder(MU);
    for b in &mut s.supports {
        let start = s.body.world_point(b.point().unwrap());
        *b = b.clone().with_seat(start, 0.3);
    }
    let push = 1.5 * MU * weight(&s);
    let loads: Loads<2> = vec![(Vector::<2>::zeros(), Vector::<2>::new(push, 0.0))];
    let mut seated_drop: f64 = 0.0;
    run(&mut s, &loads, 1.0, |s| {
        if s.body.position.x < 0.3 {
            seated_drop = seated_drop.max(HEIGHT / 2.0 - s.body.position.y);
        }
    });
    assert!(seated_drop < 1e-9, "sank {seated_drop} m on its seats");
    assert!(
        s.body.position.x > 0.3 && s.body.position.y < -0.5,
        "at {}",
        s.body.position
    );
    assert!(s.supports.iter().all(|b| b.force == Vector::<2>::zeros()));
}
