//! Overturning: a girder on its bearings with a leeward stopper, pushed horizontally at its
//! top, turns over the leeward bearing when F h > (W − 0) a, where h is the height of the push
//! above the bearing plane and a the horizontal distance from the leeward bearing to the
//! centre of mass. The stopper touches at the bearing level and is frictionless, so neither its
//! reaction nor the bearings' friction has a moment about the leeward bearing: the threshold
//! F* = W a / h is exact statics.

use super::girder::{girder, run, weight, Loads, BEARING_X, HEIGHT, WIDTH};
use crate::rigid::{RigidSystem, Support};
use crate::Vector;

/// The girder on its bearings (μ = 0.6) with the stopper at its leeward bottom corner.
fn stopped() -> RigidSystem<2> {
    let mut s = girder(0.6);
    let corner = Vector::<2>::new(WIDTH / 2.0, -HEIGHT / 2.0);
    s.supports
        .push(Support::stopper("stopper", corner, WIDTH / 2.0, -1.0, 0.0));
    s
}

/// The largest rotation angle over `seconds` under F at the top of the section's centre line.
fn tilt(f: f64, seconds: f64) -> f64 {
    let mut s = stopped();
    let loads: Loads<2> = vec![(
        Vector::<2>::new(0.0, HEIGHT / 2.0),
        Vector::<2>::new(f, 0.0),
    )];
    let mut worst: f64 = 0.0;
    let solves = run(&mut s, &loads, seconds, |s| {
        worst = worst.max(s.body.angle().abs())
    });
    if f < threshold() {
        // Standing: a converged solve is what makes the 10⁻⁹ rad bound meaningful.
        assert!(solves.residual <= s.settings.tolerance, "{solves:?}");
    }
    worst
}

fn threshold() -> f64 {
    weight(&stopped()) * BEARING_X / HEIGHT
}

/// At 0.97 F* the girder stays (rotation below 10⁻⁹ rad: the stuck contacts hold to the solve's
/// 10⁻¹² m/s tolerance); at 1.03 F* it passes 10° within 2.5 s (the net moment 0.03 W a over
/// the moment of inertia about the bearing gives 10° at ≈ 1.3 s, and the arm of the push grows
/// as it turns); it also stays against the stopper rather than sliding.
#[test]
fn girder_overturns_about_the_leeward_bearing_above_the_threshold() {
    let f_star = threshold();
    let below = tilt(0.97 * f_star, 2.0);
    assert!(below < 1e-9, "turned {below} rad at 0.97 F*");
    let above = tilt(1.03 * f_star, 2.5);
    assert!(
        above > 10f64.to_radians(),
        "turned only {above} rad at 1.03 F*"
    );
    println!(
        "0.97 F*: {below:.1e} rad; 1.03 F*: {:.1}° in 2.5 s",
        above.to_degrees()
    );
}

/// Bisection on F/F* with 1.5 s runs, "overturns" meaning a rotation above 10⁻³ rad (reached at
/// 1.001 F* in 1.5 s, so the bisection resolves ~10⁻³); 10 halvings of [0.5, 1.5]. Within 1 %.
#[test]
fn overturning_threshold_located_by_bisection() {
    let f_star = threshold();
    let (mut lo, mut hi) = (0.5, 1.5);
    for _ in 0..10 {
        let mid = 0.5 * (lo + hi);
        if tilt(mid * f_star, 1.5) > 1e-3 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let found = 0.5 * (lo + hi);
    println!("overturning threshold at {found:.4} W a / h");
    assert!((found - 1.0).abs() < 0.01, "threshold at {found} F*");
}

/// The stopper is what holds the girder at F*: without it the same push slides it off (its
/// bearings' friction 0.6 W is far below F* = 1.8 W).
#[test]
fn without_the_stopper_the_push_slides_the_girder() {
    let mut s = girder(0.6);
    let loads: Loads<2> = vec![(
        Vector::<2>::new(0.0, HEIGHT / 2.0),
        Vector::<2>::new(0.97 * threshold(), 0.0),
    )];
    run(&mut s, &loads, 0.5, |_| {});
    assert!(s.body.position.x > 0.1, "moved {}", s.body.position.x);
}
