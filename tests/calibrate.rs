//! `washout calibrate` (issue 3, paper §2.2): the still tank it builds from a production case and
//! what the density term does there. A few seconds in all (the dam break at d₀ = 0.04).

mod common;

use washout::calibrate::{recommend, still_tank, trial};
use washout::config::model::Solid;
use washout::simulation::Simulation;

const COARSE: &str = "resolution.d0=0.04";

/// The tank carries the case's resolution and scheme, its production Δt fixed and its step
/// count, and the case's water depth; nothing of the scene (bodies, gauges) comes along.
#[test]
fn the_still_tank_is_the_cases_scheme_at_its_production_step() {
    let case = common::case("dam_break_2d.yaml", &[COARSE]);
    let tank = still_tank::<2>(&case).unwrap();
    let pace = washout::cost::pace(&case, &Simulation::<2>::new(&case).unwrap());
    assert_eq!(tank.dt, pace.dt);
    assert_eq!(tank.case.simulate.time_step.fixed, Some(pace.dt));
    assert_eq!(tank.steps, pace.steps.ceil() as u64);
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
    let best = recommend(&trials).expect("an α holds");
    assert!(best.alpha > 0.0, "{best:?}");
}

/// No α is recommended when none holds: a blow-up, a drift beyond 0.1 d₀, a slope off by more
/// than 1 % or a compression left above 1 % each disqualify a trial.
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
    let spoilt = [
        washout::calibrate::Trial {
            blew_up: Some((684, "density error".into())),
            ..good.clone()
        },
        washout::calibrate::Trial {
            drift: 0.11,
            ..good.clone()
        },
        washout::calibrate::Trial {
            slope_ratio: 0.989,
            ..good.clone()
        },
        washout::calibrate::Trial {
            compression: 0.011,
            ..good.clone()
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
