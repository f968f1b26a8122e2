//! `washout calibrate` (issue 3, paper §2.2): the still tank it builds from a production case and
//! what the density term does there. About 10 s in all (the dam break at d₀ = 0.04).

mod common;

use washout::calibrate::{recommend, still_tank, trial};
use washout::config::model::Solid;
use washout::simulation::Simulation;

const COARSE: &str = "resolution.d0=0.04";

/// The tank carries the case's resolution and scheme, its production Δt fixed and its step
/// count, and the case's water depth; nothing of the scene (bodies, gauges) comes along. The
/// dam break's production Δt is its CFL limit at the free fall over its 2 m face,
/// 0.25 h/√(2gH) (the end time's g t is larger), and the steps are the end time over it.
#[test]
fn the_still_tank_is_the_cases_scheme_at_its_production_step() {
    let case = common::case("dam_break_2d.yaml", &[COARSE]);
    let tank = still_tank::<2>(&case).unwrap();
    let h = 1.5 * 0.04;
    let dt = 0.25 * h / (2.0 * 9.81 * 2.0_f64).sqrt();
    assert!(
        (tank.dt / dt - 1.0).abs() < 1e-12,
        "{} against {dt}",
        tank.dt
    );
    assert_eq!(tank.case.simulate.time_step.fixed, Some(tank.dt));
    assert_eq!(tank.steps, (0.68 / dt).ceil() as u64);
    // The 2 m column, and half as wide.
    assert!((tank.depth - 2.0).abs() < 1e-12, "{}", tank.depth);
    assert!((tank.width - 1.0).abs() < 1e-12, "{}", tank.width);
    assert!(matches!(
        tank.case.walls.as_slice(),
        [Solid::Tank { open_top: true, .. }]
    ));
    assert!(tank.case.output.gauges.is_empty() && tank.case.post.is_none());
    let (a, b) = (&tank.case.simulate, &case.simulate);
    assert_eq!(
        (a.beta, a.boundary, a.turbulence, a.shifting),
        (b.beta, b.boundary, b.turbulence, b.shifting)
    );
    assert_eq!(tank.case.resolution, case.resolution);
}

/// A case with a free body: the tank runs the case's end time at its Δt, not the extra steps
/// the cost estimate counts for the body's motion; and a case without gravity is refused.
#[test]
fn a_free_body_case_runs_its_end_time_and_no_gravity_is_refused() {
    let case = common::case("floating_box_2d.yaml", &[]);
    let tank = still_tank::<2>(&case).unwrap();
    let pace = washout::cost::pace(&case, &Simulation::<2>::new(&case).unwrap());
    assert!(pace.free_body);
    assert_eq!(tank.steps, (case.simulate.end_time / tank.dt).ceil() as u64);
    assert!((tank.steps as f64) < pace.steps);
    let mut weightless = case.clone();
    weightless.fluid.gravity = 0.0;
    let e = still_tank::<2>(&weightless).unwrap_err().to_string();
    assert!(e.contains("fluid.gravity is 0"), "{e}");
}

/// The "α = 0 must then drift or compress": from a lattice jittered by ±0.1 d₀ the
/// divergence-free projection keeps the jitter's density error (shifting may even it out a
/// little, hence half as the bound: measured 8.1 % of 8.8 % kept), while a density term removes
/// it (measured 0.7 % at α = 0.01, 0.28 % at 0.1, bound 1 %) without moving the column more
/// than 0.1 d₀ or the slope off ρg by 1 % (the hydrostatic test's bounds) over the production
/// steps (measured drift 0.009 and 0.020 d₀).
#[test]
fn alpha_zero_keeps_the_jitters_compression_and_a_density_term_removes_it() {
    let case = common::case("dam_break_2d.yaml", &[COARSE]);
    let tank = still_tank::<2>(&case).unwrap();
    let trials: Vec<_> = [0.0, 0.01, 0.1]
        .iter()
        .map(|&a| trial::<2>(&tank.case, a, tank.steps).unwrap())
        .collect();
    let zero = &trials[0];
    assert!(zero.blew_up.is_none(), "{zero:?}");
    assert!(
        zero.first_compression > 0.05 && zero.compression > 0.5 * zero.first_compression,
        "{zero:?}"
    );
    assert!(!zero.holds());
    for t in &trials[1..] {
        assert!(t.holds(), "{t:?}");
        assert!(t.compression < 0.1 * zero.compression, "{t:?}");
    }
    assert!(recommend(&trials).is_some());
}

/// No α is recommended when none holds: a blow-up, a drift beyond 0.1 d₀, a slope off by more
/// than 1 %, a compression left above 1 % or no step run each disqualify a trial.
#[test]
fn no_alpha_is_recommended_when_none_holds() {
    let good = washout::calibrate::Trial {
        alpha: 0.1,
        drift: 0.02,
        noise: 1e-4,
        slope_ratio: 1.0,
        first_compression: 0.09,
        compression: 0.003,
        blew_up: None,
    };
    assert!(good.holds());
    // Each spoilt trial has less noise than the good one, so only the rules keep it out.
    let quiet = |alpha: f64| washout::calibrate::Trial {
        alpha,
        noise: 1e-6,
        ..good.clone()
    };
    let spoilt = [
        washout::calibrate::Trial {
            blew_up: Some((684, "density error".into())),
            ..quiet(0.01)
        },
        washout::calibrate::Trial {
            drift: 0.11,
            ..quiet(0.02)
        },
        washout::calibrate::Trial {
            slope_ratio: 0.989,
            ..quiet(0.05)
        },
        washout::calibrate::Trial {
            compression: 0.011,
            ..quiet(0.2)
        },
        washout::calibrate::Trial {
            first_compression: f64::NAN,
            ..quiet(0.5)
        },
    ];
    for t in &spoilt {
        assert!(!t.holds(), "{t:?}");
    }
    assert!(recommend(&spoilt).is_none());
    let mut all = spoilt.to_vec();
    all.push(good);
    assert_eq!(recommend(&all).map(|t| t.alpha), Some(0.1));
}
