//! The computational domain: periodic axes, bounds (given or the padded bounding box of the
//! tanks, boxes and water), and the check that all water starts inside it.

use super::check::{vector, Checked, Issue, Unit};
use super::model;
use super::path::YamlPath;
use super::raw;

/// Fraction of the bounding box size added on each side of a default domain.
const PADDING: f64 = 0.1;

pub fn domain(
    raw: &raw::Domain,
    path: &YamlPath,
    dim: usize,
    fluid: &model::Fluid,
    walls: &[model::Solid],
) -> Checked<model::Domain> {
    let mut periodic = Vec::new();
    for (i, axis) in raw.periodic.iter().enumerate() {
        let at = path.key("periodic").index(i);
        let index = match (axis.as_str(), dim) {
            ("x", _) => 0,
            ("y", 3) => 1,
            ("z", _) => {
                return Err(Issue::new(
                    &at,
                    "z is the vertical (gravity) axis and cannot be periodic",
                ))
            }
            _ => {
                let names = if dim == 2 { "x" } else { "x, y" };
                return Err(Issue::new(
                    &at,
                    format!("expected one of: {names}; got \"{axis}\""),
                ));
            }
        };
        if periodic.contains(&index) {
            return Err(Issue::new(&at, format!("axis {axis} is listed twice")));
        }
        periodic.push(index);
    }
    let (box_min, box_max) = bounding_box(dim, fluid, walls);
    let padded = |k: usize, sign: f64| {
        let pad = PADDING * (box_max[k] - box_min[k]);
        if sign < 0.0 {
            box_min[k] - pad
        } else {
            box_max[k] + pad
        }
    };
    let min = match &raw.min {
        Some(v) => vector(v, &path.key("min"), dim, Unit::Metre)?,
        None => (0..dim).map(|k| padded(k, -1.0)).collect(),
    };
    let max = match &raw.max {
        Some(v) => vector(v, &path.key("max"), dim, Unit::Metre)?,
        None => (0..dim).map(|k| padded(k, 1.0)).collect(),
    };
    if let Some(k) = (0..dim).find(|&k| max[k] <= min[k]) {
        return Err(Issue::new(
            &path.key("max").index(k),
            format!(
                "expected max > min in every component, got max {} <= min {}",
                max[k], min[k]
            ),
        ));
    }
    regions_inside(fluid, &min, &max)?;
    Ok(model::Domain { periodic, min, max })
}

fn bounding_box(dim: usize, fluid: &model::Fluid, walls: &[model::Solid]) -> (Vec<f64>, Vec<f64>) {
    let mut lo = vec![f64::INFINITY; dim];
    let mut hi = vec![f64::NEG_INFINITY; dim];
    let boxes = fluid
        .regions
        .iter()
        .map(|r| (r.min.clone(), r.max.clone()))
        .chain(walls.iter().filter_map(|wall| match wall {
            model::Solid::Tank { min, max, .. } | model::Solid::Box { min, max } => {
                Some((min.clone(), max.clone()))
            }
            model::Solid::Plane { .. } => None,
            model::Solid::Mesh(mesh) => Some(mesh.geometry.bounds(dim)),
        }));
    for (min, max) in boxes {
        for k in 0..dim {
            lo[k] = lo[k].min(min[k]);
            hi[k] = hi[k].max(max[k]);
        }
    }
    (lo, hi)
}

/// The names of a case's axes (2D: x, z).
pub fn axes(dim: usize) -> &'static [&'static str] {
    if dim == 2 {
        &["x", "z"]
    } else {
        &["x", "y", "z"]
    }
}

/// The first bound of the box [lo, hi] outside the domain [min, max]: (`min` or `max`, axis,
/// value).
pub fn outside(
    lo: &[f64],
    hi: &[f64],
    min: &[f64],
    max: &[f64],
) -> Option<(&'static str, usize, f64)> {
    (0..min.len()).find_map(|k| {
        if lo[k] < min[k] {
            Some(("min", k, lo[k]))
        } else if hi[k] > max[k] {
            Some(("max", k, hi[k]))
        } else {
            None
        }
    })
}

fn regions_inside(fluid: &model::Fluid, min: &[f64], max: &[f64]) -> Checked<()> {
    let axes = axes(min.len());
    for (i, region) in fluid.regions.iter().enumerate() {
        let path = YamlPath::root().key("fluid").key("regions").index(i);
        if let Some((key, k, value)) = outside(&region.min, &region.max, min, max) {
            let (at, what, got) = match &region.mesh {
                None => (path.key(key).index(k), "region", format!("{value}")),
                Some(_) => (
                    path.key("mesh"),
                    "the region mesh's bounding box",
                    format!("{key} {value}"),
                ),
            };
            return Err(Issue::new(
                &at,
                format!(
                    "{what} lies outside the domain: expected {} in [{}, {}], got {got}",
                    axes[k], min[k], max[k]
                ),
            ));
        }
    }
    Ok(())
}
