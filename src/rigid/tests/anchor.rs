//! Anchors: hold a body point in tension and shear up to their capacity, then break for good.

use super::girder::{girder, run, weight, Loads, HEIGHT};
use crate::rigid::{RigidSystem, Support, SupportKind};
use crate::Vector;

const CAPACITY: f64 = 5.0e3;

/// The girder on frictionless bearings, anchored at the middle of its underside: the bearings
/// take only compression, so the anchor alone carries the shear and any net uplift.
fn anchored() -> RigidSystem<2> {
    let mut s = girder(0.0);
    let point = Vector::<2>::new(0.0, -HEIGHT / 2.0);
    let at = s.body.world_point(&point);
    s.supports
        .push(Support::anchor("anchor", point, at, CAPACITY));
    s
}

/// Runs `seconds` under `force` at the body point `at`; returns the system and the step at
/// which the anchor broke.
fn load(at: Vector<2>, force: Vector<2>, seconds: f64) -> (RigidSystem<2>, Option<usize>) {
    let mut s = anchored();
    let loads: Loads<2> = vec![(at, force)];
    let mut step = 0;
    let mut broke = None;
    let solves = run(&mut s, &loads, seconds, |s| {
        step += 1;
        if s.supports[2].broken && broke.is_none() {
            broke = Some(step);
        }
    });
    assert!(solves.residual <= s.settings.tolerance, "{solves:?}");
    (s, broke)
}

/// Shear, tension and both, each of magnitude k C on the anchor:
/// - shear F at the centre, no lift: the bearings carry the weight and the moment F h/2, the
///   anchor the shear alone (friction first: it takes no compression);
/// - lift W + T at the centre: the bearings unload, the anchor carries T;
/// - lift W + 0.8 k C and shear 0.6 k C through the anchor point (no moment): both at once.
///
/// At k = 0.98 the anchor holds, its reaction is −(its load) to 10⁻⁹ C (the solve's tolerance
/// over a step's velocity change) and the girder does not move (10⁻⁹ m, as for stuck
/// bearings); at k = 1.02 it breaks in the first step and the girder leaves (> 1 cm in 0.5 s).
#[test]
fn anchor_holds_up_to_its_capacity_and_breaks_above() {
    let w = weight(&anchored());
    let centre = Vector::<2>::zeros();
    let foot = Vector::<2>::new(0.0, -HEIGHT / 2.0);
    let cases = [
        (centre, 1.0, 0.0, 0.0),
        (centre, 0.0, 1.0, w),
        (foot, 0.6, 0.8, w),
    ];
    for (at, sx, sz, lift) in cases {
        let carried = |k: f64| Vector::<2>::new(sx, sz) * (k * CAPACITY);
        let applied = |k: f64| carried(k) + Vector::<2>::new(0.0, lift);
        let (held, broke) = load(at, applied(0.98), 1.0);
        assert_eq!(broke, None, "broke under 0.98 C along ({sx}, {sz})");
        let reaction = held.supports[2].force;
        let expected = -carried(0.98);
        assert!(
            (reaction - expected).norm() < 1e-9 * CAPACITY,
            "{reaction} vs {expected}"
        );
        let moved = held.body.position - anchored().body.position;
        assert!(moved.norm() < 1e-9, "moved {moved}");
        let (gone, broke) = load(at, applied(1.02), 0.5);
        assert_eq!(broke, Some(1), "along ({sx}, {sz})");
        let moved = gone.body.position - anchored().body.position;
        assert!(moved.norm() > 0.01, "moved only {moved}");
        assert_eq!(gone.supports[2].force, Vector::<2>::zeros());
    }
}

/// Broken is permanent: after an overload of one step the load drops to 0.5 C, which an
/// intact anchor would carry, and the girder keeps sliding on its frictionless bearings.
#[test]
fn a_broken_anchor_stays_broken() {
    let mut s = anchored();
    let kick: Loads<2> = vec![(Vector::<2>::zeros(), Vector::<2>::new(1.5 * CAPACITY, 0.0))];
    run(&mut s, &kick, 1e-3, |_| {});
    assert!(s.supports[2].broken);
    let gentle: Loads<2> = vec![(Vector::<2>::zeros(), Vector::<2>::new(0.5 * CAPACITY, 0.0))];
    let x0 = s.body.position.x;
    run(&mut s, &gentle, 0.5, |s| assert!(s.supports[2].broken));
    assert!(s.body.position.x - x0 > 0.01);
    assert!(matches!(s.supports[2].kind, SupportKind::Anchor { .. }));
}

/// Two anchors sharing a shear of 1.5 C hold it (0.75 C each); when one is weaker (0.5 C), it
/// breaks, its share passes to the other in the same step, and that one breaks too.
#[test]
fn load_redistributes_when_an_anchor_breaks() {
    let with = |weak: f64| {
        let mut s = girder(0.0);
        for (x, c) in [(-0.5, CAPACITY), (0.5, weak)] {
            let point = Vector::<2>::new(x, -HEIGHT / 2.0);
            let at = s.body.world_point(&point);
            s.supports.push(Support::anchor("anchor", point, at, c));
        }
        let shear: Loads<2> = vec![(Vector::<2>::zeros(), Vector::<2>::new(1.5 * CAPACITY, 0.0))];
        let mut reports = Vec::new();
        let w = super::girder::wrench(&s.body, &shear);
        reports.push(
            s.step(&w, &super::girder::gravity(), super::girder::DT)
                .broke,
        );
        (s, reports)
    };
    let (s, reports) = with(CAPACITY);
    assert_eq!(reports, [Vec::<usize>::new()]);
    assert!(!s.supports[2].broken && !s.supports[3].broken);
    let (s, reports) = with(0.5 * CAPACITY);
    assert_eq!(reports, [vec![3, 2]]);
    assert!(s.supports[2].broken && s.supports[3].broken);
}

/// Contacts first: on bearings with friction μ = 0.6 the anchor engages only when the bearings
/// slip, so a shear at the bearing level is resisted by μW + C together (the design codes'
/// sum): at 0.98 (μW + C) the anchor carries F − μW (to 10⁻⁶ of C) and holds; at 1.02 it
/// breaks and the girder slides.
#[test]
fn friction_and_anchor_resist_together() {
    let with_friction = || {
        let mut s = anchored();
        for b in &mut s.supports[..2] {
            if let SupportKind::Contact { mu, .. } = &mut b.kind {
                *mu = 0.6;
            }
        }
        s
    };
    let w = weight(&anchored());
    let resistance = 0.6 * w + CAPACITY;
    let foot = Vector::<2>::new(0.0, -HEIGHT / 2.0);
    for (k, holds) in [(0.98, true), (1.02, false)] {
        let mut s = with_friction();
        let loads: Loads<2> = vec![(foot, Vector::<2>::new(k * resistance, 0.0))];
        let solves = run(&mut s, &loads, 0.5, |_| {});
        assert!(solves.residual <= s.settings.tolerance, "{solves:?}");
        println!("{k} (μW + C): broken {}, {solves:?}", s.supports[2].broken);
        assert_eq!(s.supports[2].broken, !holds, "at {k} (μW + C)");
        if holds {
            let carried = -s.supports[2].force.x;
            let expected = k * resistance - 0.6 * w;
            assert!(
                (carried - expected).abs() < 1e-6 * CAPACITY,
                "{carried} vs {expected}"
            );
            assert!(s.body.position.x.abs() < 1e-9);
        } else {
            assert!(s.body.position.x > 0.01);
        }
    }
}
