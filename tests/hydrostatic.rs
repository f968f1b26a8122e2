//! Hydrostatic tanks at rest (core issue): pressure slope within 1 % of ρg, zero level within
//! one d₀ of the particle surface, wall force within 1 % of the water's weight, no fluid
//! particle inside a wall, max speed below 1 % of √(gH), surface drift below 0.1 d₀.
//! The 2D tank runs the core issue's 10⁴ steps, the 3D one 300 (about 20 s). The wall force is
//! the surface integral of DESIGN §2.
//! Reference: exact hydrostatics (tests/data/hydrostatic_exact_pressure_profile_H1m.csv).

mod common;

use washout::analysis::{fit_hydrostatic, mean_height};
use washout::config::model::Case;
use washout::geometry::Solids;
use washout::simulation::Simulation;
use washout::Vector;

struct Still {
    slope_ratio: f64,
    zero_offset_d0: f64,
    force_ratio: f64,
    inside_walls: usize,
    speed_ratio: f64,
    drift_d0: f64,
    profile_error: f64,
    /// Largest |p_face − ρg(z₀ − z_face)|/(ρgH) over the wet first-layer wall particles more
    /// than d₀ below the surface, p_face = p_w + ρ₀ d f_v·n̂ at the face point x_w + d n̂: the
    /// Neumann condition (eq. 16) and its sign, on every wall orientation of the case.
    face_error: f64,
}

fn run_still<const D: usize>(case: &Case, steps: u64) -> (Still, Simulation<D>) {
    let mut sim = Simulation::<D>::new(case).unwrap();
    let h0 = mean_height(&sim);
    for _ in 0..steps {
        sim.step().unwrap_or_else(|e| panic!("{e}"));
    }
    let g = case.fluid.gravity;
    let fit = fit_hydrostatic(&sim, g);
    let n = sim.state.fluid.len() as f64;
    let weight = n * sim.par.mass * g;
    let f = sim
        .body_forces()
        .iter()
        .fold(Vector::<D>::zeros(), |f, b| f + b.surface);
    let solids = Solids::<D>::from_config(&case.walls, &case.bodies);
    let inside = sim
        .state
        .fluid
        .pos
        .iter()
        .filter(|x| solids.distance(x).map(|(s, _, _)| s < 0.0).unwrap_or(false))
        .count();
    let depth = fit.surface;
    let u_max = sim.state.fluid.max_speed();
    let w = &sim.state.walls;
    let rho = sim.par.rho0;
    let face_error = (0..w.len())
        .filter(|&k| !w.dry[k] && w.dist[k] < sim.par.d0)
        .map(|k| {
            let face = w.pos[k] + w.normal[k] * w.dist[k];
            let p_face = w.p[k] + rho * w.dist[k] * w.f_marker[k].dot(&w.normal[k]);
            (face[D - 1], p_face)
        })
        .filter(|&(z, _)| z < fit.surface - sim.par.d0)
        .map(|(z, p)| ((p - rho * g * (fit.zero_level - z)) / (rho * g * depth)).abs())
        .fold(0.0, f64::max);
    // The fitted line against the exact profile of the reference file, rescaled to this depth.
    let reference = common::reference("hydrostatic_exact_pressure_profile_H1m.csv");
    let profile_error = reference
        .iter()
        .map(|row| {
            let (z, p) = (row[0] * depth, row[1] / 9810.0 * rho * g * depth);
            let fitted = rho * g * fit.slope_ratio * (fit.zero_level - z);
            ((fitted - p) / (rho * g * depth)).abs()
        })
        .fold(0.0, f64::max);
    (
        Still {
            slope_ratio: fit.slope_ratio,
            zero_offset_d0: (fit.zero_level - fit.surface) / sim.par.d0,
            force_ratio: -f[D - 1] / weight,
            inside_walls: inside,
            speed_ratio: u_max / (g * depth).sqrt(),
            drift_d0: 2.0 * (mean_height(&sim) - h0) / sim.par.d0,
            profile_error,
            face_error,
        },
        sim,
    )
}

fn assert_still(tag: &str, s: &Still) {
    eprintln!(
        "{tag}: slope/ρg = {:.5}, zero level − surface = {:+.3} d0, wall force/weight = {:.5}, \
         inside walls = {}, max speed/√(gH) = {:.2e}, drift = {:+.4} d0, profile error = {:.2e}, \
         wall face pressure error = {:.2e}",
        s.slope_ratio,
        s.zero_offset_d0,
        s.force_ratio,
        s.inside_walls,
        s.speed_ratio,
        s.drift_d0,
        s.profile_error,
        s.face_error
    );
    assert!(
        (s.slope_ratio - 1.0).abs() < 0.01,
        "{tag}: slope {}",
        s.slope_ratio
    );
    assert!(
        s.zero_offset_d0.abs() < 1.0,
        "{tag}: zero level {} d0 off",
        s.zero_offset_d0
    );
    assert!(
        (s.force_ratio - 1.0).abs() < 0.01,
        "{tag}: wall force/weight {}",
        s.force_ratio
    );
    assert_eq!(s.inside_walls, 0, "{tag}: fluid particles inside walls");
    assert!(
        s.speed_ratio < 0.01,
        "{tag}: max speed {} √(gH)",
        s.speed_ratio
    );
    assert!(s.drift_d0.abs() < 0.1, "{tag}: drift {} d0", s.drift_d0);
    assert!(
        s.face_error < 0.01,
        "{tag}: wall face pressure off hydrostatics by {} ρgH",
        s.face_error
    );
}

#[test]
fn tank_2d_at_rest_for_ten_thousand_steps() {
    let case = common::case("hydrostatic_2d.yaml", &[]);
    let (s, sim) = run_still::<2>(&case, 10_000);
    assert!(sim.par.d0 * 40.0 <= 1.0 + 1e-12, "H/d0 must be at least 40");
    assert_still("2D tank", &s);
}

#[test]
fn tank_3d_at_rest() {
    let case = common::case("hydrostatic_3d.yaml", &[]);
    let (s, _) = run_still::<3>(&case, 300);
    assert_still("3D tank", &s);
}

/// A 30° plane floor rising to the right wall: a staircase of wall particles whose normals and
/// distances are not lattice-aligned, so the Neumann sign is tested off the axes.
#[test]
fn tank_2d_with_a_30_degree_wall() {
    let case = common::case("hydrostatic_slope_2d.yaml", &[]);
    let (s, _) = run_still::<2>(&case, 1000);
    assert_still("30° wall", &s);
}

/// A fixed box submerged mid-depth: its underside is a lid (wall normal pointing down), and the
/// force on it is the buoyancy ρ g V (Archimedes), within 1 %.
#[test]
fn tank_2d_with_a_submerged_box_lid() {
    let case = common::case("hydrostatic_lid_2d.yaml", &[]);
    let (s, sim) = run_still::<2>(&case, 1000);
    assert_still("submerged box", &s);
    let forces = sim.body_forces();
    let f = forces[1].surface;
    let pair = forces[1].pair.total();
    eprintln!("box: pair force {:?}", pair.as_slice());
    let buoyancy = sim.par.rho0 * case.fluid.gravity * 0.3 * 0.2;
    eprintln!("box: F = {:?}, buoyancy = {buoyancy}", f.as_slice());
    assert!(
        (f[1] / buoyancy - 1.0).abs() < 0.01,
        "box lift {} vs buoyancy {buoyancy}",
        f[1]
    );
    assert!(
        f[0].abs() < 0.01 * buoyancy,
        "box horizontal force {}",
        f[0]
    );
}

/// The 15 m storage of the wash-out scenarios (issue 8's extreme water column) at the
/// scenarios' d₀ = 0.2 m (H/d₀ = 75), 2 m wide, for 2000 steps (20 s at the largest Δt,
/// 0.01 s): the same criteria as the 1 m tank, so at 15 × the pressure (1.5·10⁵ Pa at the
/// bottom) the solve's relative tolerance and the Neumann jump must still hold hydrostatics.
#[test]
fn tank_2d_fifteen_metres_deep() {
    let case = common::case(
        "hydrostatic_2d.yaml",
        &[
            "resolution.d0=0.2",
            "fluid.regions[0].max=[2.0, 15.0]",
            "walls[0].tank.max=[2.0, 16.0]",
            "domain.min=[-1.0, -1.0]",
            "domain.max=[3.0, 17.0]",
            "output.gauges=[]",
        ],
    );
    let (s, sim) = run_still::<2>(&case, 2000);
    assert!((sim.state.fluid.pos.iter().map(|x| x[1]).fold(0.0, f64::max) - 14.9).abs() < 0.2);
    assert_still("15 m column", &s);
}
