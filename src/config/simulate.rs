//! The `simulate` section: methods, relaxation, free surface, shifting, solver and time step.

use super::check::{real, real_or, whole, Checked, Issue, Range, Unit};
use super::model::{self, FreeSurfaceRule};
use super::path::YamlPath;
use super::raw;
use crate::linalg::ilu::{DEFAULT_PARTS as DEFAULT_ILU_PARTS, MAX_PARTS as MAX_ILU_PARTS};

pub fn simulate(raw: &raw::Simulate, path: &YamlPath, dim: usize) -> Checked<model::Simulate> {
    let at = |key: &str| path.key(key);
    let plain = |num: Option<&raw::Num>, default: f64, key: &str, range: Range| {
        real_or(num, default, &at(key), range, Unit::Plain)
    };
    let relaxation = match (&raw.alpha, &raw.alpha_tau) {
        (Some(_), Some(_)) => {
            return Err(Issue::new(
                &at("alpha_tau"),
                "alpha and alpha_tau are exclusive; give one of them",
            ))
        }
        (Some(alpha), None) => {
            model::Relaxation::Alpha(real(alpha, &at("alpha"), Range::UNIT, Unit::Plain)?)
        }
        (None, Some(tau)) => {
            model::Relaxation::Tau(real(tau, &at("alpha_tau"), Range::POSITIVE, Unit::Second)?)
        }
        (None, None) => model::Relaxation::Alpha(0.1),
    };
    let turbulence = raw.turbulence.unwrap_or(model::Turbulence::None);
    let wall_model = raw.wall_model.unwrap_or(model::WallModel::None);
    if wall_model == model::WallModel::LogLaw && turbulence != model::Turbulence::Sps {
        return Err(Issue::new(
            &at("wall_model"),
            "log_law is the wall of a turbulent flow: it needs turbulence: sps",
        ));
    }
    let boundary = raw.boundary.unwrap_or(model::BoundaryKind::VirtualMarker);
    if wall_model == model::WallModel::LogLaw && boundary != model::BoundaryKind::VirtualMarker {
        return Err(Issue::new(
            &at("wall_model"),
            "log_law reads the flow at the virtual markers: it needs boundary: virtual_marker",
        ));
    }
    Ok(model::Simulate {
        end_time: real(
            &raw.end_time,
            &at("end_time"),
            Range::POSITIVE,
            Unit::Second,
        )?,
        boundary,
        beta: plain(raw.beta.as_ref(), 0.8, "beta", Range::UNIT)?,
        relaxation,
        position_theta: plain(
            raw.position_theta.as_ref(),
            0.5,
            "position_theta",
            Range::closed(-0.5, 1.0),
        )?,
        density_dead_band: plain(
            raw.density_dead_band.as_ref(),
            1.0e-3,
            "density_dead_band",
            Range::closed(0.0, 0.1),
        )?,
        turbulence,
        smagorinsky: plain(
            raw.smagorinsky.as_ref(),
            0.12,
            "smagorinsky",
            Range::open(0.0, 1.0),
        )?,
        wall_model,
        free_surface: free_surface(&raw.free_surface, &at("free_surface"), dim)?,
        shifting: raw
            .shifting
            .as_ref()
            .map(|s| shifting(s, &at("shifting")))
            .transpose()?,
        solver: solver(&raw.solver, &at("solver"))?,
        time_step: time_step(&raw.time_step, &at("time_step"))?,
        blow_up: blow_up(&raw.blow_up, &at("blow_up"))?,
        checkpoint: match &raw.checkpoint {
            Some(c) => checkpoint(c, &at("checkpoint"))?,
            None => model::Checkpoint::default(),
        },
    })
}

fn checkpoint(raw: &raw::Checkpoint, path: &YamlPath) -> Checked<model::Checkpoint> {
    if raw.every_time.is_none() && raw.every_wall_minutes.is_none() {
        return Err(Issue::new(
            path,
            "expected every_time (simulated seconds) or every_wall_minutes, or both",
        ));
    }
    let positive =
        |num: &raw::Num, key: &str, unit| real(num, &path.key(key), Range::POSITIVE, unit);
    Ok(model::Checkpoint {
        every_time: raw
            .every_time
            .as_ref()
            .map(|n| positive(n, "every_time", Unit::Second))
            .transpose()?,
        every_wall_minutes: raw
            .every_wall_minutes
            .as_ref()
            .map(|n| positive(n, "every_wall_minutes", Unit::Plain))
            .transpose()?,
    })
}

fn free_surface(
    raw: &raw::FreeSurface,
    path: &YamlPath,
    dim: usize,
) -> Checked<model::FreeSurface> {
    let rule = raw.rule.unwrap_or(FreeSurfaceRule::Divergence);
    let default = match (rule, dim) {
        (FreeSurfaceRule::Divergence, 2) => 1.5,
        (FreeSurfaceRule::Divergence, _) => 2.4,
        (FreeSurfaceRule::Density, _) => 0.97,
    };
    let threshold = real_or(
        raw.threshold.as_ref(),
        default,
        &path.key("threshold"),
        Range::POSITIVE,
        Unit::Plain,
    )?;
    Ok(model::FreeSurface { rule, threshold })
}

fn shifting(raw: &raw::Shifting, path: &YamlPath) -> Checked<model::Shifting> {
    Ok(model::Shifting {
        coefficient: real_or(
            raw.coefficient.as_ref(),
            0.2,
            &path.key("coefficient"),
            Range::closed(0.0, 10.0),
            Unit::Plain,
        )?,
        max_fraction: real_or(
            raw.max_fraction.as_ref(),
            0.1,
            &path.key("max_fraction"),
            Range::left_open(0.0, 0.5),
            Unit::Plain,
        )?,
    })
}

/// The parallel parts of the ILU(0) factor: DEFAULT_ILU_PARTS unless given, at most
/// MAX_ILU_PARTS (each part is a slab whose faces become separator rows solved in sequence).
fn ilu_parts(raw: Option<&raw::Num>, path: &YamlPath) -> Checked<usize> {
    let Some(num) = raw else {
        return Ok(DEFAULT_ILU_PARTS);
    };
    let parts = whole(num, path, 1)?;
    if parts > MAX_ILU_PARTS as i64 {
        return Err(Issue::new(
            path,
            format!("expected a whole number of parts from 1 to {MAX_ILU_PARTS}, got {parts}"),
        ));
    }
    Ok(parts as usize)
}

fn solver(raw: &raw::Solver, path: &YamlPath) -> Checked<model::Solver> {
    let max_iterations = match &raw.max_iterations {
        Some(num) => whole(num, &path.key("max_iterations"), 1)?,
        None => 2000,
    };
    Ok(model::Solver {
        tolerance: real_or(
            raw.tolerance.as_ref(),
            1.0e-6,
            &path.key("tolerance"),
            Range::left_open(0.0, 0.1),
            Unit::Plain,
        )?,
        max_iterations: usize::try_from(max_iterations).map_err(|_| {
            Issue::new(
                &path.key("max_iterations"),
                "expected a smaller whole number",
            )
        })?,
        preconditioner: raw.preconditioner.unwrap_or_default(),
        ilu_parts: ilu_parts(raw.ilu_parts.as_ref(), &path.key("ilu_parts"))?,
    })
}

fn time_step(raw: &raw::TimeStep, path: &YamlPath) -> Checked<model::TimeStep> {
    let plain = |num: Option<&raw::Num>, default: f64, key: &str, range: Range| {
        real_or(num, default, &path.key(key), range, Unit::Plain)
    };
    Ok(model::TimeStep {
        // Up to 2: a step of Courant number 2 moves a particle by the kernel's support radius
        // 2h, past every neighbour its lists were built with. From cfl ≈ 1 on the force limit
        // on the whole acceleration sets Δt instead (the dam break and the inflow channel take
        // the same steps at 1, 1.25, 2 and 4; VALIDATION.md, "Stability at the extremes").
        cfl: plain(raw.cfl.as_ref(), 0.25, "cfl", Range::left_open(0.0, 2.0))?,
        viscous: plain(
            raw.viscous.as_ref(),
            0.125,
            "viscous",
            Range::left_open(0.0, 0.5),
        )?,
        force: plain(
            raw.force.as_ref(),
            0.25,
            "force",
            Range::left_open(0.0, 1.0),
        )?,
        max: real_or(
            raw.max.as_ref(),
            0.01,
            &path.key("max"),
            Range::POSITIVE,
            Unit::Second,
        )?,
        fixed: raw
            .fixed
            .as_ref()
            .map(|num| real(num, &path.key("fixed"), Range::POSITIVE, Unit::Second))
            .transpose()?,
    })
}

fn blow_up(raw: &raw::BlowUp, path: &YamlPath) -> Checked<model::BlowUp> {
    Ok(model::BlowUp {
        max_density_error: real_or(
            raw.max_density_error.as_ref(),
            0.5,
            &path.key("max_density_error"),
            Range::POSITIVE,
            Unit::Plain,
        )?,
        max_speed: real_or(
            raw.max_speed.as_ref(),
            100.0,
            &path.key("max_speed"),
            Range::POSITIVE,
            Unit::Speed,
        )?,
    })
}
