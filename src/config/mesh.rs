//! The `mesh` key of a wall or a fluid region: a mesh file with its units and placement, loaded
//! and checked here so that every problem with it is reported at its YAML key and line.

use super::check::{real_or, vector, Checked, Issue, Range, Unit};
use super::model::{MeshGeometry, MeshWall};
use super::path::YamlPath;
use super::raw;
use crate::geometry::{MeshSolid, Placement, Section, Units};
use std::path::Path;

use std::sync::Arc;

/// Density of a solid for its mass properties when the case gives none [kg/m³]: reinforced
/// concrete.
pub const DEFAULT_DENSITY: f64 = 2500.0;

fn triple(v: Option<&raw::Vector>, path: &YamlPath, unit: Unit) -> Checked<[f64; 3]> {
    match v {
        Some(v) => {
            let v = vector(v, path, 3, unit)?;
            Ok([v[0], v[1], v[2]])
        }
        None => Ok([0.0; 3]),
    }
}

/// A mesh wall: the geometry, filled or a shell, and its density.
pub fn wall(raw: &raw::Mesh, path: &YamlPath, dim: usize, case_file: &Path) -> Checked<MeshWall> {
    Ok(MeshWall {
        geometry: geometry(raw, path, dim, case_file)?,
        fill: raw.fill.unwrap_or(false),
        density: real_or(
            raw.density.as_ref(),
            DEFAULT_DENSITY,
            &path.key("density"),
            Range::POSITIVE,
            Unit::Density,
        )?,
    })
}

/// The mesh of a fluid region: the geometry only; `fill` and `density` belong to walls.
pub fn region(
    raw: &raw::Mesh,
    path: &YamlPath,
    dim: usize,
    case_file: &Path,
) -> Checked<MeshGeometry> {
    for (key, given) in [
        ("fill", raw.fill.is_some()),
        ("density", raw.density.is_some()),
    ] {
        if given {
            return Err(Issue::new(
                &path.key(key),
                format!(
                    "{key} is for mesh walls only: a fluid region's mesh is filled with water \
                     of fluid.density"
                ),
            ));
        }
    }
    geometry(raw, path, dim, case_file)
}

/// Load, place and check the mesh file (and slice it in 2D).
fn geometry(
    raw: &raw::Mesh,
    path: &YamlPath,
    dim: usize,
    case_file: &Path,
) -> Checked<MeshGeometry> {
    let units = match raw.units.as_deref() {
        None => Units::Metre,
        Some(name) => Units::parse(name).ok_or_else(|| {
            Issue::new(
                &path.key("units"),
                format!(
                    "expected one of: {}; got \"{name}\"",
                    Units::NAMES.join(", ")
                ),
            )
        })?,
    };
    let placement = Placement {
        units,
        scale: real_or(
            raw.scale.as_ref(),
            1.0,
            &path.key("scale"),
            Range::POSITIVE,
            Unit::Plain,
        )?,
        rotate_deg: triple(
            raw.rotate_deg.as_ref(),
            &path.key("rotate_deg"),
            Unit::Degree,
        )?,
        translate: triple(raw.translate.as_ref(), &path.key("translate"), Unit::Metre)?,
    };
    let slice_y = real_or(
        raw.slice_y.as_ref(),
        0.0,
        &path.key("slice_y"),
        Range::ANY,
        Unit::Metre,
    )?;
    if dim == 3 && raw.slice_y.is_some() {
        return Err(Issue::new(
            &path.key("slice_y"),
            "slice_y is for 2D cases only: a 3D case uses the whole mesh",
        ));
    }
    let file = case_file.parent().unwrap_or(Path::new("")).join(&raw.file);
    let solid = MeshSolid::load(&file, &placement)
        .map_err(|e| Issue::new(&path.key("file"), e.to_string()))?;
    let section = if dim == 2 {
        let section = Section::slice(&solid, slice_y).ok_or_else(|| {
            Issue::new(
                &path.key("slice_y"),
                format!(
                    "the plane y = {slice_y} misses the mesh {} (its y range is [{}, {}] m \
                     after placement): choose a slice_y inside it",
                    file.display(),
                    solid.lo[1],
                    solid.hi[1]
                ),
            )
        })?;
        Some(Arc::new(section))
    } else {
        None
    };
    Ok(MeshGeometry {
        file,
        placement,
        solid: Arc::new(solid),
        section,
    })
}
