//! The inflow buffer and the outflow plane (issue #6) on cases/inflow_channel_2d.yaml: a flat
//! channel, h_in = 0.2 m at U = 0.5 m/s (q = U h_in = 0.1 m²/s), d₀ = 0.02 (10 rows across the
//! inflow), a weir of 0.06 m whose downstream face is the outflow plane. Run once to t = 6 s
//! (~1300 steps, ~7 s on 2 threads) for the discharge and volume tests.

mod common;

use std::collections::HashSet;
use std::sync::OnceLock;
use washout::simulation::Simulation;

const U: f64 = 0.5;
const H_IN: f64 = 0.2;
const END: f64 = 6.0;
/// The discharge is averaged over [T0, END]: after the first adjustment of the level between
/// the buffer and the weir (the first ~1.5 s: the drawdown from the initial 0.2 m).
const T0: f64 = 2.0;
/// The reach the flux is averaged over: from 0.05 m (about one kernel support) downstream of
/// the buffer's exit at x = 0.2 m to 0.45 m.
const REACH: (f64, f64) = (0.25, 0.45);

struct Run {
    /// Time average over [T0, END] of the reach's volume flux (m/ρ₀) Σ u_x / L.
    discharge: f64,
    /// U h_in (t_end − 0): what the buffer promises to deliver.
    promised: f64,
    /// Particle volume m/ρ₀ of the deleted particles, and the change of the stored particles.
    out: f64,
    stored_change: f64,
    particle_volume: f64,
    ids_unique: bool,
    next_id_above: bool,
    wall_seconds: f64,
}

fn run() -> &'static Run {
    static RUN: OnceLock<Run> = OnceLock::new();
    RUN.get_or_init(|| {
        let start = std::time::Instant::now();
        let case = common::case("inflow_channel_2d.yaml", &["simulate.end_time=6"]);
        let mut sim = Simulation::<2>::new(&case).unwrap();
        let v = washout::scenario::flow::particle_volume(&sim.par);
        let n0 = sim.state.fluid.len() as f64;
        let (a, b) = REACH;
        let (mut integral, mut window) = (0.0, 0.0);
        while sim.state.time < END - 1e-12 {
            let rep = sim.step().unwrap();
            if sim.state.time > T0 {
                let f = &sim.state.fluid;
                let flux: f64 = (0..f.len())
                    .filter(|&i| f.pos[i][0] >= a && f.pos[i][0] < b)
                    .map(|i| f.vel[i][0])
                    .sum::<f64>()
                    * v
                    / (b - a);
                integral += flux * rep.dt;
                window += rep.dt;
            }
        }
        let st = &sim.state;
        let ids: HashSet<u32> = st.fluid.id.iter().copied().collect();
        Run {
            discharge: integral / window,
            promised: U * H_IN * st.time,
            out: st.flow.deleted as f64 * v,
            stored_change: (st.fluid.len() as f64 - n0) * v,
            particle_volume: v,
            ids_unique: ids.len() == st.fluid.len(),
            next_id_above: st.fluid.id.iter().all(|&i| i < st.flow.next_id),
            wall_seconds: start.elapsed().as_secs_f64(),
        }
    })
}

/// Once the level between buffer and weir has settled, the water passing the reach is what the
/// buffer makes: mass conservation makes the time-averaged discharge uniform along the channel,
/// and it differs from U h_in only by the change of the water stored upstream of the reach over
/// the window, divided by the window. That storage is the buffer's (constant to one layer,
/// h_in d₀ = 0.004 m², 1 % of q × 4 s) and the 0.05–0.25 m downstream of it, whose level
/// swings by ±5 mm with the buffer–weir seiche (period ~1.2 s): ±0.001 m², 0.25 % of q × 4 s.
/// Together they bound the error by 1 %.
#[test]
fn discharge_downstream_of_the_inflow_is_u_h_in() {
    let r = run();
    let q = U * H_IN;
    let error = r.discharge / q - 1.0;
    eprintln!(
        "discharge {:.5} m²/s, U h_in = {q}, error {:+.3} % (run {:.1} s wall)",
        r.discharge,
        100.0 * error,
        r.wall_seconds
    );
    assert!(
        error.abs() < 0.01,
        "discharge error {:+.3} %",
        100.0 * error
    );
}

/// in = out + stored: the volume U h_in t the inflow promises against the volume deleted plus
/// the change of the volume stored, both from the particle volume m/ρ₀ = d₀² (the solver's
/// particle mass is ρ₀ d₀², so m/ρ₀ is the water volume a particle carries). It fails if the
/// buffer makes layers at another rate than its travel (a layer per step, per Δt, a wrong row
/// count) or if particles vanish other than through the outflow; the layer in the making (up to
/// h_in d₀ = 0.004 m² of the 0.6 m² in) is the only expected difference.
#[test]
fn volume_balance_in_equals_out_plus_stored() {
    let r = run();
    assert_eq!(r.particle_volume, 0.02f64.powi(2));
    assert!(r.out > 0.3, "the outflow deleted only {} m²", r.out);
    let residual = r.promised - r.out - r.stored_change;
    let error = residual / r.promised;
    eprintln!(
        "in {:.5} m², out {:.5} m², stored change {:+.5} m², residual {:+.3} % of in",
        r.promised,
        r.out,
        r.stored_change,
        100.0 * error
    );
    assert!(
        error.abs() < 0.01,
        "volume balance off by {:+.3} %",
        100.0 * error
    );
}

#[test]
fn made_particles_have_new_unique_ids() {
    let r = run();
    assert!(r.ids_unique, "two particles share an id");
    assert!(r.next_id_above, "an id at or above the next id");
}

/// The set-up error of the channel with `set`, which must contain `expected`.
fn assert_refused(set: &str, expected: &str) {
    let case = common::case("inflow_channel_2d.yaml", &[set]);
    let err = Simulation::<2>::new(&case)
        .err()
        .expect("set-up accepted")
        .to_string();
    assert!(err.contains(expected), "{err}");
}

/// A buffer whose depth is not whole lattice rows would deliver another discharge than U h_in;
/// one shorter than two kernel supports has no room for fluid rows behind the hydrostatic ones:
/// both refused at set-up.
#[test]
fn a_buffer_off_the_lattice_or_too_short_is_refused() {
    assert_refused(
        "inflow.depth=0.19",
        "inflow: the buffer's cross-section holds 9 lattice points",
    );
    assert_refused(
        "inflow.max=[0.1, 0.4]",
        "inflow: the buffer is 0.1 m long, 1.67 kernel supports; it needs at least 2",
    );
}

/// `--set` reaches the new sections like any other key.
#[test]
fn overrides_set_the_inflow_and_the_outflow() {
    let case = common::case(
        "inflow_channel_2d.yaml",
        &["inflow.velocity=1.0", "outflow.x=1.3"],
    );
    let inflow = case.inflow.expect("inflow");
    assert_eq!((inflow.velocity, inflow.depth), (1.0, 0.2));
    assert_eq!(case.outflow.map(|o| o.x), Some(1.3));
}

/// `washout check` tells what the inflow adds: particles per layer and per second, discharge.
#[test]
fn check_counts_the_particles_the_inflow_makes() {
    let case = common::case("inflow_channel_2d.yaml", &[]);
    let text = washout::check::describe::<2>(&case).unwrap();
    assert!(
        text.contains("inflow: 10 particles a layer, 250 made per second (about 1500 to t = 6 s; the estimates above count 0 of them, an outflow deletes what overfills the reach to it), discharge 1.0000e-1 m²/s"),
        "{text}"
    );
}

/// 3D (cases/inflow_channel_3d.yaml, d₀ = 0.04, a width of 5 columns, periodic across): the
/// buffer makes layers over the whole width, so the volume made is U h_in W t to within the layer
/// in the making (h_in W d₀, 2 % of in at t = 2 s), and new ids stay unique.
#[test]
fn the_3d_buffer_makes_u_h_in_w_t() {
    let case = common::case("inflow_channel_3d.yaml", &[]);
    let mut sim = Simulation::<3>::new(&case).unwrap();
    while sim.state.time < case.simulate.end_time - 1e-12 {
        sim.step().unwrap();
    }
    let st = &sim.state;
    let v = washout::scenario::flow::particle_volume(&sim.par);
    let made = st.flow.created as f64 * v;
    let promised = U * H_IN * 0.2 * st.time;
    let layer = H_IN * 0.2 * 0.04;
    assert!(
        made <= promised + 1e-12 && promised - made < layer,
        "made {made} m³, promised {promised} m³"
    );
    let ids: HashSet<u32> = st.fluid.id.iter().copied().collect();
    assert_eq!(ids.len(), st.fluid.len());
    assert!(st.flow.deleted > 0);
}
