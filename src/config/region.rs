//! A fluid region: an axis-aligned box (`min`, `max`) or the inside of a closed mesh (`mesh`,
//! the same keys as a mesh wall, loaded by the same code), with its initial velocity.

use super::check::{vector, Checked, Issue, Unit};
use super::model;
use super::path::YamlPath;
use super::raw;
use super::validate::bounds;
use std::path::Path;

pub fn region(
    raw: &raw::Region,
    path: &YamlPath,
    dim: usize,
    case_file: &Path,
) -> Checked<model::Region> {
    let (min, max, mesh) = match (&raw.min, &raw.max, &raw.mesh) {
        (Some(min), Some(max), None) => {
            let (min, max) = bounds(min, max, path, dim)?;
            (min, max, None)
        }
        (None, None, Some(mesh)) => {
            let mesh = super::mesh::region(mesh, &path.key("mesh"), dim, case_file)?;
            let (min, max) = mesh.bounds(dim);
            (min, max, Some(mesh))
        }
        (_, _, Some(_)) => {
            return Err(Issue::new(
                path,
                "expected either min and max (a box) or mesh (a closed mesh), not both",
            ))
        }
        (min, _, None) => {
            let (given, missing) = if min.is_some() {
                ("min", "max")
            } else {
                ("max", "min")
            };
            let got = if raw.min.is_none() && raw.max.is_none() {
                "neither".to_string()
            } else {
                format!("{given} without {missing}")
            };
            return Err(Issue::new(
                path,
                format!("expected min and max (a box) or mesh (a closed mesh), got {got}"),
            ));
        }
    };
    let velocity = match &raw.velocity {
        Some(v) => vector(v, &path.key("velocity"), dim, Unit::Speed)?,
        None => vec![0.0; dim],
    };
    Ok(model::Region {
        min,
        max,
        velocity,
        carve: raw.carve.unwrap_or(false),
        mesh,
    })
}
