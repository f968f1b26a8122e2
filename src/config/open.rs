//! The open boundaries of a case: the inflow buffer (`inflow:`) and the outflow plane
//! (`outflow:`), checked against the domain and each other.

use super::check::{real, Checked, Issue, Range, Unit};
use super::domain::{axes, outside};
use super::model;
use super::path::YamlPath;
use super::raw;
use super::validate::bounds;

pub fn inflow(
    raw: &raw::Inflow,
    path: &YamlPath,
    dim: usize,
    domain: &model::Domain,
) -> Checked<model::Inflow> {
    let (min, max) = bounds(&raw.min, &raw.max, path, dim)?;
    if let Some((key, k, value)) = outside(&min, &max, &domain.min, &domain.max) {
        return Err(Issue::new(
            &path.key(key).index(k),
            format!(
                "the inflow box lies outside the domain: expected {} in [{}, {}], got {value}",
                axes(dim)[k],
                domain.min[k],
                domain.max[k]
            ),
        ));
    }
    let depth = real(&raw.depth, &path.key("depth"), Range::POSITIVE, Unit::Metre)?;
    let height = max[dim - 1] - min[dim - 1];
    if depth > height {
        return Err(Issue::new(
            &path.key("depth"),
            format!("expected a depth within the inflow box's height {height}, got {depth}"),
        ));
    }
    let velocity = real(
        &raw.velocity,
        &path.key("velocity"),
        Range::POSITIVE,
        Unit::Speed,
    )?;
    Ok(model::Inflow {
        min,
        max,
        depth,
        velocity,
    })
}

/// The outflow plane: downstream of the inflow buffer, and at least h inside the domain's
/// downstream end, since a particle crosses the plane (by less than the CFL step, under h)
/// before it is deleted at the end of the step.
pub fn outflow(
    raw: &raw::Outflow,
    path: &YamlPath,
    domain: &model::Domain,
    inflow: Option<&model::Inflow>,
    h: f64,
) -> Checked<model::Outflow> {
    let at = path.key("x");
    let x = real(&raw.x, &at, Range::ANY, Unit::Metre)?;
    let end = domain.max[0] - h;
    if x < domain.min[0] || x > end {
        return Err(Issue::new(
            &at,
            format!(
                "expected x in [{}, {end}] (the domain, less h = {h} at its downstream end: a \
                 particle crosses the plane before it is deleted), got {x}",
                domain.min[0]
            ),
        ));
    }
    if let Some(buffer) = inflow {
        if x <= buffer.max[0] {
            return Err(Issue::new(
                &at,
                format!(
                    "expected x downstream of the inflow buffer (> inflow.max x = {}), got {x}",
                    buffer.max[0]
                ),
            ));
        }
    }
    Ok(model::Outflow { x })
}
