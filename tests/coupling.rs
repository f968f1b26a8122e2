//! The force-based fluid–rigid coupling (issue 6) at rest: loads, body and supports in one
//! chain, without the moving-wall noise (ARCHITECTURE.md, "Moving bodies", says what a moving
//! body still lacks).

mod common;

use washout::simulation::Simulation;

/// A buoyant box held under water by two anchors: together they carry the net buoyancy
/// (ρ_w − ρ_s) g V within 1 % (the still submerged box of tests/forces.rs gets its buoyancy to
/// 0.3 %; the rest is the anchor's share of the pair-force noise), and the box stays within
/// 10⁻⁶ m of where it started (the anchor's drift correction, rigid/solver.rs, at rest).
#[test]
fn anchored_buoyant_box_loads_its_anchor_with_the_net_buoyancy() {
    let case = common::case("anchored_box_2d.yaml", &[]);
    let mut sim = Simulation::<2>::new(&case).unwrap();
    let x0 = sim.state.bodies[0].body.position;
    let net = (case.fluid.density - 500.0) * case.fluid.gravity * 0.4 * 0.2;
    for _ in 0..200 {
        sim.step().unwrap_or_else(|e| panic!("{e}"));
    }
    let s = &sim.state.bodies[0];
    let anchor = s.supports[0].force + s.supports[1].force;
    eprintln!(
        "t {:.3}: anchor {:?} / net buoyancy {net:.2}, fluid {:?}, moved {:.2e} m",
        sim.state.time,
        anchor.as_slice(),
        sim.loads[0].total().as_slice(),
        (s.body.position - x0).norm()
    );
    assert!(
        (-anchor[1] / net - 1.0).abs() < 0.01,
        "anchor {anchor:?} vs {net}"
    );
    assert!(anchor[0].abs() < 0.01 * net, "anchor {anchor:?}");
    assert!((s.body.position - x0).norm() < 1e-6);
    assert!(s.supports.iter().all(|a| !a.broken));
    // Equal anchors share equally (rigid/solver.rs: the minimum-norm split).
    let share = s.supports[0].force[1] / s.supports[1].force[1];
    assert!((share - 1.0).abs() < 0.01, "left/right {share}");
}

/// The box on a single anchor at its centre of mass: neutrally stable in rotation, so a
/// torque the coupling makes up in phase with the rotation grows it. Over 2 s (the time the
/// earlier coupling took to tip it over: from 10⁻⁸ rad it grew threefold every 0.1 s) it must
/// stay level within 10⁻⁶ rad, about 20× the pair-force noise it settles at (at most 4.5·10⁻⁸ rad over 4 s);
/// the anchor carries the net buoyancy within 1 % as on two.
#[test]
fn pivoted_buoyant_box_stays_level() {
    let case = common::case("pivoted_box_2d.yaml", &["simulate.end_time=2.0"]);
    let mut sim = Simulation::<2>::new(&case).unwrap();
    let net = (case.fluid.density - 500.0) * case.fluid.gravity * 0.4 * 0.2;
    let mut worst: f64 = 0.0;
    while sim.state.time < 2.0 {
        sim.step().unwrap_or_else(|e| panic!("{e}"));
        worst = worst.max(sim.state.bodies[0].body.angle().abs());
    }
    let s = &sim.state.bodies[0];
    eprintln!(
        "t {:.3}: largest |angle| {worst:.2e} rad, ω {:.2e} rad/s, anchor {:?}",
        sim.state.time,
        s.body.angular_velocity().y,
        s.supports[0].force.as_slice()
    );
    assert!(worst < 1e-6, "turned {worst:.2e} rad");
    assert!((-s.supports[0].force[1] / net - 1.0).abs() < 0.01);
}

/// The same box started spinning at ω₀ = 0.05 rad/s (d₀ = 0.02, 2 s). Submerged and pinned
/// at its centre, nothing restores or drives it: it loses spin at once to the water's added
/// inertia (the impulsive start; a 2:1 rectangle in unbounded water keeps about half, here
/// 0.029 rad/s after the first step; largest |ω| after 0.1 s 0.018), then can only keep turning or slow down under the
/// viscous drag. So after 0.1 s |ω| must stay at or below its value after the first step,
/// and the first step must have taken spin off. Before the surface-integral load and the
/// first-layer velocity condition (ARCHITECTURE.md, "Moving bodies") it swung back and forth
/// with a growing amplitude (2.3 rad/s, blow-up at 2.8 s at this spacing; at 0.43 s at d₀ = 0.01).
#[test]
fn spun_pivoted_box_does_not_gain_spin() {
    let case = common::case(
        "pivoted_box_2d.yaml",
        &[
            "resolution.d0=0.02",
            "simulate.end_time=2.0",
            "walls[1].body.angular_velocity=[0,0.05,0]",
        ],
    );
    let mut sim = Simulation::<2>::new(&case).unwrap();
    sim.step().unwrap_or_else(|e| panic!("{e}"));
    let first = sim.state.bodies[0].body.angular_velocity().y;
    let mut worst: f64 = 0.0;
    while sim.state.time < 2.0 {
        sim.step().unwrap_or_else(|e| panic!("{e}"));
        if sim.state.time >= 0.1 {
            worst = worst.max(sim.state.bodies[0].body.angular_velocity().y.abs());
        }
    }
    let s = &sim.state.bodies[0];
    eprintln!(
        "ω after the first step {first:.4} rad/s, largest |ω| after 0.1 s {worst:.4}, at {:.3} s \
         ω {:.4}, angle {:.4} rad",
        sim.state.time,
        s.body.angular_velocity().y,
        s.body.angle()
    );
    assert!(first > 0.0 && first < 0.8 * 0.05, "first step ω {first}");
    assert!(worst <= first.abs(), "|ω| grew to {worst} from {first}");
}

/// The real girder segment submerged in still water on its two bearings
/// (cases/girder_still_2d.yaml): its webs, flanges and deck are thinner than the kernel support
/// (one particle thick at d₀ = 0.2, two at 0.1), the case the ghosts behind thin plates exist
/// for (voxelize::ghost). Over 200 steps the water's vertical load must stay the buoyancy
/// ρ_w g A within 1 % (the surface integral is exact for a hydrostatic pressure, so 1 % is
/// the room the still water's own noise needs; measured 2·10⁻⁶), its horizontal load zero within 1 % of that, each
/// bearing must carry (W − B)/2 within 1 %, and the girder must not move (10⁻⁶ m). Before
/// the ghosts the load at the first step was −46 kN/m (downward, against +32 kN/m) and the water
/// blew up within 0.9 s. The same holds for the girder as a PMS body (coupling::pms), whose
/// mass, and so whose buoyancy ρ_w/ρ_s M g, are its particles' (3 % under the section's at
/// d₀ = 0.2: the lattice's area), from its second step on: in its first step the projection
/// moves the body as the free heavy fluid it solves it as, and 1.7 % of the buoyancy goes to
/// setting the water around it moving (its added mass) before the bearings stop it; from the
/// second step on within 0.6 %, after ten within 0.15 %. At d₀ = 0.1 the PMS girder does not
/// hold (its load strays 12 % within 1 s: the supports act after the projection,
/// ARCHITECTURE.md "PMS bodies"), so it is tested at d₀ = 0.2 only.
#[test]
fn submerged_real_girder_on_its_bearings_feels_its_buoyancy() {
    for (d0, coupling) in [("0.2", "force"), ("0.1", "force"), ("0.2", "pms")] {
        let sets = [
            format!("resolution.d0={d0}"),
            format!("walls[1].body.coupling={coupling}"),
        ];
        let case = common::case("girder_still_2d.yaml", &[&sets[0], &sets[1]]);
        let d0 = format!("{d0} {coupling}");
        let mut sim = Simulation::<2>::new(&case).unwrap();
        let body = &sim.state.bodies[0].body;
        let (x0, mass) = (body.position, body.mass);
        let g = case.fluid.gravity;
        let buoyancy = case.fluid.density / 2500.0 * mass * g;
        let half = 0.5 * (mass * g - buoyancy);
        let mut worst: f64 = 0.0;
        for step in 0..200 {
            sim.step().unwrap_or_else(|e| panic!("d0 {d0}: {e}"));
            if coupling == "pms" && step == 0 {
                continue;
            }
            let load = sim.loads[0].total();
            let s = &sim.state.bodies[0];
            let errors = [
                load[1] / buoyancy - 1.0,
                load[0] / buoyancy,
                s.supports[0].force[1] / half - 1.0,
                s.supports[1].force[1] / half - 1.0,
            ];
            worst = errors.iter().fold(worst, |w, e| w.max(e.abs()));
        }
        let moved = (sim.state.bodies[0].body.position - x0).norm();
        eprintln!(
            "d0 {d0}: t {:.2} s, buoyancy {buoyancy:.1} N/m, largest relative error {worst:.2e}, \
             moved {moved:.1e} m",
            sim.state.time
        );
        assert!(worst < 0.01, "d0 {d0}: relative error {worst}");
        assert!(moved < 1e-6, "d0 {d0}: moved {moved} m");
    }
}

/// The 2000 kg/m³ box of cases/sinking_box_2d.yaml, released 0.05 m over the floor (force-based,
/// d₀ = 0.02: 10 particles tall), sinks and comes to rest on it (the criterion). The
/// last row of water under it has no room once the gap is under a lattice row, and is deleted
/// (isph::contact::SQUEEZE_GAP); before that rule the box hovered 0.65 d₀ over the floor on
/// four trapped particles (ρ 1150–1216 kg/m³) until one was pushed through the floor at
/// t = 0.44 s. Bounds:
/// - it reaches the floor (the `ground` contact carries load) by t = 0.5 s: no sooner than the
///   0.14 s of a fall at (1 − ρ_w/ρ_s) g without drag or added mass; measured 0.285 s here
///   (0.308 s, here and at d₀ = 0.01, before the interior expansion was relaxed);
/// - from 0.3 s after its arrival to t = 1.5 s the contact holds at every step, the box within
///   0.01 d₀ of the floor and 0.02 d₀ of where it stood then, and level within 10⁻³ rad (a 2 cm
///   rise of one corner is 0.1 rad). It rests with a stick–slip jitter: the water's horizontal
///   load at rest has single-step spikes of ±1100 N/m (its pressure noise at the bottom
///   corners) above the friction μN ≈ 800 N/m, each slipping it 0.1 mm (0.006 d₀) at up to
///   1.5 cm/s; the speed bound is a quarter of its 0.2 m/s sinking speed;
/// - the water's mean vertical load at rest lies between its two limits: −p_top A (no water
///   under the box, the top at 0.2 m depth: −785 N/m) and the buoyancy ρ_w g V (+785 N/m);
///   measured −58 N/m here, −505 N/m at d₀ = 0.01 (the contact seals as d₀ falls);
/// - the water deleted from the gap is counted (flow.squeezed) and is under 1 % of the water
///   (one row under the box: 0.6 %), and the particles left are the initial ones less it.
#[test]
fn sinking_box_comes_to_rest_on_the_floor() {
    let case = common::case(
        "sinking_box_2d.yaml",
        &["resolution.d0=0.02", "simulate.end_time=1.5"],
    );
    let mut sim = Simulation::<2>::new(&case).unwrap();
    let n0 = sim.state.fluid.len() as u64;
    let d0 = case.resolution.d0;
    let (g, rho_w) = (case.fluid.gravity, case.fluid.density);
    let (width, height, depth) = (0.4, 0.2, 0.4);
    let z_rest = 0.5 * height;
    let limit = rho_w * g * width * height;
    let top = -rho_w * g * (depth - height) * width;
    let mut arrival = None;
    let mut rest_x = None;
    let (mut load, mut samples) = (0.0, 0);
    while sim.state.time < case.simulate.end_time {
        sim.step().unwrap_or_else(|e| panic!("{e}"));
        let t = sim.state.time;
        let s = &sim.state.bodies[0];
        let holds = s.supports[0].loaded();
        if arrival.is_none() && holds {
            arrival = Some(t);
        }
        let Some(t_arrival) = arrival else { continue };
        if t < t_arrival + 0.3 {
            continue;
        }
        let b = &s.body;
        let tilt = b.orientation.angle();
        let x0 = *rest_x.get_or_insert(b.position[0]);
        assert!(holds, "t {t:.3}: the box left the floor");
        assert!(
            (b.position[1] - z_rest).abs() < 0.01 * d0,
            "t {t:.3}: z {}",
            b.position[1]
        );
        assert!(
            (b.position[0] - x0).abs() < 0.02 * d0,
            "t {t:.3}: x {} from {x0}",
            b.position[0]
        );
        assert!(b.velocity.norm() < 0.05, "t {t:.3}: v {}", b.velocity);
        assert!(tilt < 1e-3, "t {t:.3}: tilt {tilt}");
        load += sim.loads[0].total()[1];
        samples += 1;
    }
    let t_arrival = arrival.expect("the box never reached the floor");
    let load = load / samples as f64;
    let flow = &sim.state.flow;
    eprintln!(
        "on the floor at t = {t_arrival:.3} s; mean water load at rest {load:.1} N/m \
         (limits {top:.1}, {limit:.1}) over {samples} steps; squeezed {} of {n0} particles",
        flow.squeezed
    );
    assert!((0.14..0.5).contains(&t_arrival), "arrival {t_arrival}");
    assert!(samples > 50, "{samples} steps at rest");
    assert!((top..limit).contains(&load), "load {load}");
    assert!(flow.squeezed * 100 < n0, "{} squeezed", flow.squeezed);
    assert_eq!(sim.state.fluid.len() as u64, n0 - flow.squeezed);
}

/// The real girder released 0.2 m above two piers in still water (cases/girder_pier_drop_2d.yaml,
/// PMS, d₀ = 0.2) lands on their tops and rests there: the contact support of coupling::collide
/// with the girder's section (its outline extruded across y) against the piers' boxes. Bounds:
/// it reaches the piers within 1 s (a fall at (1 − ρ_w/ρ_s) g without drag would take 0.26 s;
/// measured 0.34 s), and from 0.3 s after it to 2 s its underside stays on the piers' tops
/// (z = 9.8 m): each pier line's point (3.15 m either side of the centre) within 0.01 d₀ of
/// its rest, the contact carrying load in at least 90 % of the steps, and the girder slower
/// than 0.1 m/s (a tenth of its fall speed). The PMS load is noisy (spikes of up to twice the
/// weight less the buoyancy), so the contact may let go for a step. Measured: |z − rest| ≤
/// 0.38 mm, |θ| ≤ 1.1·10⁻⁴ rad (the points within 0.73 mm), |v| ≤ 0.026 m/s, held in all 137
/// steps (with the piers' faces off the lattice by d₀/4: 0.76 mm, 2.2·10⁻⁴ rad, 0.051 m/s,
/// held in 129). This tests the contact, not the fall: the PMS girder falls too fast, as if
/// the water in its pockets and between the piers were not there (the force-based girder,
/// whose fall converges with d₀, sinks 0.12 m in 3 s; VALIDATION.md "Contact with piers"),
/// which is what brings it to the piers within the test's seconds.
#[test]
fn girder_released_over_piers_comes_to_rest_on_them() {
    let case = common::case("girder_pier_drop_2d.yaml", &["simulate.end_time=2.0"]);
    let mut sim = Simulation::<2>::new(&case).unwrap();
    let d0 = case.resolution.d0;
    let z0 = sim.state.bodies[0].body.position[1];
    let rest = z0 - 0.2;
    let mut arrival = None;
    let (mut worst, mut fastest, mut tilt): (f64, f64, f64) = (0.0, 0.0, 0.0);
    let (mut held, mut steps) = (0, 0);
    while sim.state.time < case.simulate.end_time {
        sim.step().unwrap_or_else(|e| panic!("{e}"));
        let t = sim.state.time;
        let s = &sim.state.bodies[0];
        if arrival.is_none() && s.supports[0].loaded() {
            arrival = Some(t);
        }
        let Some(t_arrival) = arrival else { continue };
        if t < t_arrival + 0.3 {
            continue;
        }
        let b = &s.body;
        worst = worst.max((b.position[1] - rest).abs());
        fastest = fastest.max(b.velocity.norm());
        tilt = tilt.max(b.angle().abs());
        held += usize::from(s.supports[0].loaded());
        steps += 1;
    }
    let t_arrival = arrival.expect("the girder never reached the piers");
    eprintln!(
        "on the piers at t = {t_arrival:.3} s; then |z − rest| ≤ {worst:.2e} m, |v| ≤ \
         {fastest:.2e} m/s, |θ| ≤ {tilt:.1e} rad, held in {held} of {steps} steps"
    );
    assert!(t_arrival < 1.0, "arrival {t_arrival}");
    assert!(steps > 50, "{steps} steps at rest");
    let half_span = 3.15;
    assert!(
        worst + tilt * half_span < 0.01 * d0,
        "|z − rest| {worst}, tilt {tilt}"
    );
    assert!(fastest < 0.1, "speed {fastest}");
    assert!(held * 10 >= steps * 9, "held in {held} of {steps} steps");
}
