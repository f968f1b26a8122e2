//! `washout check`: validate a case and say what it will cost before it runs (DESIGN §3).

use crate::config::model::Case;
use crate::simulation::Simulation;

/// Bytes per particle held by the solver: state, neighbour lists, matrix row, solver vectors.
fn bytes_per_particle(dim: usize, neighbors: f64) -> f64 {
    let state = (4 * dim + 4) as f64 * 8.0;
    let lists = 2.0 * neighbors * 4.0;
    let matrix = neighbors * 12.0;
    let solver = 8.0 * 8.0;
    state + lists + matrix + solver
}

pub fn describe<const D: usize>(case: &Case) -> anyhow::Result<String> {
    let sim = Simulation::<D>::new(case)?;
    let par = &sim.par;
    let nf = sim.setup.fluid;
    let nw = sim.setup.walls;
    let nb = sim.neighborhood();
    let mean_nb = nb.fluid.total_pairs() as f64 / nf.max(1) as f64;
    // Speed scale: initial velocity, or the free-fall speed over the fluid's height.
    let z = D - 1;
    let (lo, hi) = sim
        .state
        .fluid
        .pos
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x[z]), b.max(x[z]))
        });
    let u0 = sim.state.fluid.max_speed();
    let u_scale = u0.max((2.0 * case.fluid.gravity * (hi - lo).max(par.d0)).sqrt());
    let dt = crate::isph::initial_dt(par, u_scale);
    let steps = (case.simulate.end_time / dt).ceil();
    let mem = bytes_per_particle(D, mean_nb) * (nf + nw) as f64 / 1e6;
    let mut out = format!(
        "{}: {}D, d0 = {} m, h = {:.4} m ({:?})\n  particles: {nf} fluid + {nw} wall ({} lattice points carved out by solids)\n  \
         neighbours per fluid particle: {mean_nb:.1}\n  estimated Δt ≈ {dt:.3e} s at U ≈ {u_scale:.2} m/s → about {steps} steps to t = {} s\n  \
         estimated memory: {mem:.0} MB",
        case.path.display(),
        D,
        par.d0,
        par.kernel.h,
        par.kernel.kind,
        sim.setup.dropped,
        case.simulate.end_time
    );
    let (advice, warnings) = crate::voxelize::advice::advice(case);
    for line in advice {
        out.push_str(&format!("\n  {line}"));
    }
    for w in warnings {
        out.push_str(&format!("\n  warning: {w}"));
    }
    let column = (hi - lo + par.d0) / par.d0;
    if column < 10.0 {
        out.push_str(&format!(
            "\n  warning: only {column:.0} particles over the water depth; below 10 the pressure field is poorly resolved"
        ));
    }
    if let Some(buffer) = &par.inflow {
        let per_second = buffer.layer.len() as f64 * buffer.velocity[0] / par.d0;
        out.push_str(&format!(
            "\n  inflow: {} particles a layer, {per_second:.0} made per second (about {:.0} to t = {} s), discharge {:.4e} m{}/s",
            buffer.layer.len(),
            per_second * case.simulate.end_time,
            case.simulate.end_time,
            buffer.section * buffer.velocity[0],
            if D == 2 { "²" } else { "³" },
        ));
    }
    Ok(out)
}
