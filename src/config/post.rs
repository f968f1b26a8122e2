//! The `post` section: the force filter, the girder's body name, its dimensions for the
//! design-code comparison and its supports for the wash-out verdict.

use super::check::{name, real, real_or, whole, Checked, Issue, Range, Unit};
use super::model::{self, GaugeKind};
use super::path::YamlPath;
use super::raw;

pub fn post(
    raw: &raw::Post,
    path: &YamlPath,
    dim: usize,
    output: &model::Output,
) -> Checked<model::Post> {
    let at = |key: &str| path.key(key);
    let order = match &raw.order {
        Some(n) => whole(n, &at("order"), 1)?,
        None => 4,
    };
    if order > 8 {
        return Err(Issue::new(
            &at("order"),
            format!("expected a Butterworth order from 1 to 8, got {order}"),
        ));
    }
    Ok(model::Post {
        cutoff_hz: real(
            &raw.cutoff_hz,
            &at("cutoff_hz"),
            Range::POSITIVE,
            Unit::Frequency,
        )?,
        order: order as usize,
        body: raw
            .body
            .as_ref()
            .map(|b| name(b, &at("body")))
            .transpose()?,
        design: raw
            .design
            .as_ref()
            .map(|d| design(d, &at("design"), dim, output))
            .transpose()?,
        supports: raw
            .supports
            .as_ref()
            .map(|s| supports(s, &at("supports"), dim))
            .transpose()?,
    })
}

fn metres(num: &raw::Num, path: &YamlPath) -> Checked<f64> {
    real(num, path, Range::POSITIVE, Unit::Metre)
}

fn design(
    raw: &raw::Design,
    path: &YamlPath,
    dim: usize,
    output: &model::Output,
) -> Checked<model::Design> {
    let at = |key: &str| path.key(key);
    let speed = match (&raw.velocity, &raw.velocity_gauge) {
        (Some(v), None) => {
            model::DesignSpeed::Value(real(v, &at("velocity"), Range::POSITIVE, Unit::Speed)?)
        }
        (None, Some(g)) => {
            let known = output
                .gauges
                .iter()
                .any(|x| &x.name == g && x.kind == GaugeKind::Velocity);
            if !known {
                let velocity: Vec<&str> = output
                    .gauges
                    .iter()
                    .filter(|x| x.kind == GaugeKind::Velocity)
                    .map(|x| x.name.as_str())
                    .collect();
                return Err(Issue::new(
                    &at("velocity_gauge"),
                    format!(
                        "expected the name of a velocity gauge of output.gauges ({}), got \"{g}\"",
                        if velocity.is_empty() {
                            "the case has none".to_string()
                        } else {
                            velocity.join(", ")
                        }
                    ),
                ));
            }
            model::DesignSpeed::Gauge(g.clone())
        }
        _ => {
            return Err(Issue::new(
                path,
                "expected exactly one of: velocity (m/s), velocity_gauge (a gauge name)",
            ))
        }
    };
    let span = match (dim, &raw.span) {
        (2, Some(_)) => {
            return Err(Issue::new(
                &at("span"),
                "a 2D case gives forces per metre of span: remove span",
            ))
        }
        (2, None) => 1.0,
        (_, Some(s)) => metres(s, &at("span"))?,
        (_, None) => {
            return Err(Issue::new(
                path,
                "expected span (m), the girder length the 3D force acts on",
            ))
        }
    };
    Ok(model::Design {
        width: metres(&raw.width, &at("width"))?,
        depth: metres(&raw.depth, &at("depth"))?,
        span,
        speed,
    })
}

fn supports(raw: &raw::Supports, path: &YamlPath, dim: usize) -> Checked<crate::post::Supports> {
    let at = |key: &str| path.key(key);
    let weight = match (&raw.weight, &raw.density, &raw.area) {
        (Some(w), None, None) => real(w, &at("weight"), Range::POSITIVE, Unit::Force)?,
        (None, Some(rho), Some(area)) if dim == 2 => {
            let rho = real(rho, &at("density"), Range::POSITIVE, Unit::Density)?;
            let area = real(area, &at("area"), Range::POSITIVE, Unit::Area)?;
            rho * 9.81 * area
        }
        (None, Some(_), Some(_)) => {
            return Err(Issue::new(
                &at("density"),
                "density and area give a weight per metre of span (2D); a 3D case needs weight (N)",
            ))
        }
        _ => return Err(Issue::new(
            path,
            "expected weight (N, N/m in 2D), or density (kg/m3) and area (m2) of the cross-section",
        )),
    };
    let weight_arm = real(
        &raw.weight_arm,
        &at("weight_arm"),
        Range::NON_NEGATIVE,
        Unit::Metre,
    )?;
    Ok(crate::post::Supports {
        friction: real(
            &raw.friction,
            &at("friction"),
            Range::NON_NEGATIVE,
            Unit::Plain,
        )?,
        anchor_capacity: real_or(
            raw.anchor_capacity.as_ref(),
            0.0,
            &at("anchor_capacity"),
            Range::NON_NEGATIVE,
            Unit::Force,
        )?,
        weight,
        weight_arm,
        centre_arm: real_or(
            raw.centre_arm.as_ref(),
            weight_arm,
            &at("centre_arm"),
            Range::ANY,
            Unit::Metre,
        )?,
        centre_height: real(
            &raw.centre_height,
            &at("centre_height"),
            Range::ANY,
            Unit::Metre,
        )?,
    })
}
