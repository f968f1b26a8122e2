//! Forces on a fixed solid (issue 5): still water around a submerged box that is rotated and
//! off the tank's centre line, so that no symmetry cancels an error.

mod common;

use washout::config::model::Solid;
use washout::simulation::Simulation;

/// Archimedes in 2D: F_z = ρ g A per unit width, F_x = 0, from both force evaluations.
/// Tolerances (issue 5): 1 % of the buoyancy for each component — the hydrostatic tests hold
/// the pressure field to 1e-5 (tests/hydrostatic.rs), so what remains is the discretisation
/// of the force on a staircase of wall particles under a 20° face — and 2 % between the pair
/// forces and the surface integral, which discretise the same force differently.
#[test]
fn submerged_rotated_box_feels_its_buoyancy() {
    let case = common::case("buoyancy_box_2d.yaml", &[]);
    let Solid::Mesh(wall) = &case.walls[1] else {
        panic!("the box is a mesh")
    };
    // The section's exact area (0.08 m²), not the particles'.
    let area = wall.geometry.section.as_ref().unwrap().area();
    let buoyancy = case.fluid.density * case.fluid.gravity * area;
    let mut sim = Simulation::<2>::new(&case).unwrap();
    for step in 0..200 {
        sim.step().unwrap_or_else(|e| panic!("{e}"));
        if step % 50 == 49 {
            let f = sim.body_forces()[1];
            eprintln!(
                "step {} t {:.4}: pair {:?} surface {:?} / {buoyancy}, u_max {:.2e}",
                step + 1,
                sim.state.time,
                (f.pair.total() / buoyancy).as_slice(),
                (f.surface / buoyancy).as_slice(),
                sim.state.fluid.max_speed()
            );
        }
    }
    let f = sim.body_forces()[1];
    for (name, force) in [("pair", f.pair.total()), ("surface", f.surface)] {
        assert!(
            (force[1] / buoyancy - 1.0).abs() < 0.01,
            "{name}: lift {} vs buoyancy {buoyancy}",
            force[1]
        );
        assert!(
            force[0].abs() < 0.01 * buoyancy,
            "{name}: horizontal force {} vs buoyancy {buoyancy}",
            force[0]
        );
    }
    let gap = (f.pair.total() - f.surface).norm() / f.surface.norm();
    assert!(gap < 0.02, "pair and surface forces differ by {gap}");
    // The buoyancy acts through the centroid of the displaced water, the box's own centroid
    // (the moment's reference point): no moment, within 1 % of buoyancy × the box's width.
    for (name, m) in [("pair", f.pair.moment[1]), ("surface", f.surface_moment[1])] {
        eprintln!(
            "{name}: M_y / (buoyancy × 0.4 m) = {:.2e}",
            m / (buoyancy * 0.4)
        );
        assert!(m.abs() < 0.01 * buoyancy * 0.4, "{name}: moment {m}");
    }
}

/// The wall-pressure gauge reads the hydrostatic face pressure ρ g (H − z) on the floor and a
/// side wall of the still tank, and 0 on the dry wall above the water line. Tolerance 10⁻⁴
/// ρgH: the face pressure of the surface integral is exact to 10⁻⁸ on the still box above.
#[test]
fn wall_pressure_gauge_reads_hydrostatics_and_air() {
    use washout::config::model::{Gauge, GaugeKind};
    let case = common::case("hydrostatic_2d.yaml", &[]);
    let mut sim = Simulation::<2>::new(&case).unwrap();
    for _ in 0..100 {
        sim.step().unwrap_or_else(|e| panic!("{e}"));
    }
    let rho_g = case.fluid.density * case.fluid.gravity;
    let depth = 1.0;
    for (at, expected) in [
        ([0.25, 0.0], rho_g * depth),
        ([0.0, 0.5], rho_g * 0.5),
        ([0.5, 0.25], rho_g * 0.75),
        ([0.0, 1.2], 0.0),
    ] {
        let gauge = Gauge {
            name: "sensor".into(),
            kind: GaugeKind::WallPressure,
            at: at.to_vec(),
        };
        let p = sim.gauge(&gauge)[0];
        eprintln!("wall pressure at {at:?}: {p:.4} Pa, expected {expected:.4}");
        assert!(
            (p - expected).abs() < 1e-4 * rho_g * depth,
            "wall pressure at {at:?}: {p} vs {expected}"
        );
    }
}

/// The tank's floor and four side walls as five separate solids, 3D, still water 0.2 m deep
/// at d₀ = 0.025 (8 particles deep): each side wall's horizontal force is ρ g H² W / 2 (the
/// hydrostatic pressure on a vertical face, exact). The surface integral must give it within
/// 1 % (its Neumann extrapolation is exact for the linear field); the pair forces summed over
/// all five solids must give the water's weight and no horizontal force, within 1 %. Per
/// solid the pair forces are not asserted: at a junction of two solids the water's pairs
/// with the other solid's wall particles carry part of this face's load (measured 2026-12-17:
/// the side walls 0.897 of ρgH²W/2 in 3D, three junctions a face, 0.971 in 2D, one;
/// VALIDATION.md, "Forces at junctions").
#[test]
fn side_walls_of_a_still_tank_as_separate_solids() {
    let text = "version: 1
case: side_walls_3d
dimension: 3
fluid:
  regions: [ { min: [0.0, 0.0, 0.0], max: [0.3, 0.3, 0.2] } ]
walls:
  - { name: floor, box: { min: [-0.1, -0.1, -0.1], max: [0.4, 0.4, 0.0] } }
  - { name: left, box: { min: [-0.1, 0.0, 0.0], max: [0.0, 0.3, 0.35] } }
  - { name: right, box: { min: [0.3, 0.0, 0.0], max: [0.4, 0.3, 0.35] } }
  - { name: front, box: { min: [-0.1, -0.1, 0.0], max: [0.4, 0.0, 0.35] } }
  - { name: back, box: { min: [-0.1, 0.3, 0.0], max: [0.4, 0.4, 0.35] } }
domain: { min: [-0.2, -0.2, -0.2], max: [0.5, 0.5, 0.5] }
resolution: { d0: 0.025, h_over_d0: 1.3 }
simulate: { end_time: 0.3, beta: 0.8, alpha: 0.1 }
";
    let path = std::path::Path::new("side_walls_3d.yaml");
    let case = washout::config::load_case_text(text, path, &[]).unwrap();
    let mut sim = Simulation::<3>::new(&case).unwrap();
    while sim.state.time < case.simulate.end_time {
        sim.step().unwrap_or_else(|e| panic!("{e}"));
    }
    let (rho, g, h, w) = (case.fluid.density, case.fluid.gravity, 0.2, 0.3);
    let face = 0.5 * rho * g * h * h * w;
    let weight = rho * g * 0.3 * 0.3 * h;
    let f = sim.body_forces();
    // Outward normal of each side wall's face, into the water: the water pushes along −n.
    for (k, axis, sign) in [(1, 0, 1.0), (2, 0, -1.0), (3, 1, 1.0), (4, 1, -1.0)] {
        let pushed = -sign * f[k].surface[axis];
        eprintln!(
            "{}: surface {:.4}, pair {:.4} of ρgH²W/2 = {face:.3} N",
            case.wall_names[k],
            pushed / face,
            -sign * f[k].pair.total()[axis] / face
        );
        assert!((pushed / face - 1.0).abs() < 0.01, "{}", case.wall_names[k]);
    }
    let total = f
        .iter()
        .fold(nalgebra::Vector3::zeros(), |s, b| s + b.pair.total());
    eprintln!("pair forces over all solids: {total:?} (weight {weight:.3} N)");
    assert!((-total[2] / weight - 1.0).abs() < 0.01, "{total:?}");
    assert!(
        total[0].abs().max(total[1].abs()) < 0.01 * weight,
        "{total:?}"
    );
}
