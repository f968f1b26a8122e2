//! `washout check`: validate a case and say what it will cost before it runs (DESIGN §3).

use crate::config::model::Case;
use crate::simulation::Simulation;

pub fn describe<const D: usize>(case: &Case) -> anyhow::Result<String> {
    let mut sim = Simulation::<D>::new(case)?;
    let nf = sim.setup.fluid;
    let nw = sim.setup.walls;
    let threads = rayon::current_num_threads();
    let (lo, hi) = crate::analysis::height_range(&sim);
    let cost = crate::cost::estimate(case, &mut sim);
    let par = &sim.par;
    let mut out = format!(
        "{}: {}D, d0 = {} m, h = {:.4} m ({:?})\n  particles: {nf} fluid + {nw} wall ({} lattice points carved out by solids)\n  \
         neighbours per fluid particle: {:.1}\n  estimated Δt ≈ {:.3e} s at U ≈ {:.2} m/s (the initial speed and the free fall over a {:.3} m free face, at most g t) → about {} steps to t = {} s\n  \
         estimated cost: about {:.0} pressure-solve iterations a step, {} of wall time on {threads} thread{} ({}), {:.0} MB of memory",
        case.path.display(),
        D,
        par.d0,
        par.kernel.h,
        par.kernel.kind,
        sim.setup.dropped,
        cost.neighbours,
        cost.dt,
        cost.speed,
        cost.free_face,
        cost.steps,
        case.simulate.end_time,
        cost.iterations,
        duration(cost.wall_seconds),
        if threads == 1 { "" } else { "s" },
        match cost.timed_steps {
            0 => "a step failed when timed: from the particle count alone".to_string(),
            n if cost.timed_particles == cost.particles => {
                format!("{n} steps timed here at {:.3} s each", cost.step_seconds)
            }
            n => format!(
                "{n} steps timed here at d0 = {:.4} m ({} particles), {:.3} s each scaled to this spacing",
                cost.timed_d0, cost.timed_particles, cost.step_seconds
            ),
        },
        cost.memory_mb,
    );
    let (advice, warnings) = crate::voxelize::advice::advice(case);
    for line in advice {
        out.push_str(&format!("\n  {line}"));
    }
    for w in warnings
        .into_iter()
        .chain(crate::voxelize::alignment::warnings::<D>(case))
        .chain(crate::gauge_placement::warnings::<D>(case))
    {
        out.push_str(&format!("\n  warning: {w}"));
    }
    let column = (hi - lo + par.d0) / par.d0;
    if column < 10.0 {
        out.push_str(&format!(
            "\n  warning: only {column:.0} particles over the water depth; below 10 the pressure field is poorly resolved"
        ));
    }
    if let Some(buffer) = &par.inflow {
        let counted = if par.outflow.is_some() {
            format!(
                "; the estimates above count {:.0} of them, an outflow deletes what overfills the reach to it",
                cost.inflow_particles
            )
        } else {
            ", all in the estimates above".to_string()
        };
        out.push_str(&format!(
            "\n  inflow: {} particles a layer, {:.0} made per second (about {:.0} to t = {} s{counted}), discharge {:.4e} m{}/s",
            buffer.layer.len(),
            cost.inflow_per_second,
            cost.inflow_made,
            case.simulate.end_time,
            buffer.section * buffer.velocity[0],
            if D == 2 { "²" } else { "³" },
        ));
    }
    Ok(out)
}

/// A wall time as seconds, minutes or hours.
fn duration(seconds: f64) -> String {
    match seconds {
        s if s < 120.0 => format!("{s:.0} s"),
        s if s < 7200.0 => format!("{:.0} min", s / 60.0),
        s => format!("{:.1} h", s / 3600.0),
    }
}
