//! Raw case → validated [`model::Case`]: ranges, vector lengths, defaults and cross-field
//! checks. The first problem found is returned.

use super::check::{name, real, real_or, vector, whole, Checked, Issue, Range, Unit};
use super::domain::domain;
use super::model;
use super::path::YamlPath;
use super::raw;
use super::simulate::simulate;
use std::collections::HashSet;
use std::path::Path;

/// Schema versions this crate reads.
pub const SUPPORTED_VERSIONS: &[i64] = &[1];

pub fn version(num: &raw::Num, path: &YamlPath) -> Checked<()> {
    let version = whole(num, path, 0)?;
    if SUPPORTED_VERSIONS.contains(&version) {
        return Ok(());
    }
    let supported: Vec<String> = SUPPORTED_VERSIONS.iter().map(i64::to_string).collect();
    Err(Issue::new(
        path,
        format!(
            "unsupported version {version}; supported versions: {}",
            supported.join(", ")
        ),
    ))
}

pub fn case(raw: &raw::Case, file: &Path) -> Checked<model::Case> {
    let root = YamlPath::root();
    version(&raw.version, &root.key("version"))?;
    let dimension_path = root.key("dimension");
    let dimension = match whole(&raw.dimension, &dimension_path, 0)? {
        2 => 2,
        3 => 3,
        other => {
            return Err(Issue::new(
                &dimension_path,
                format!("expected 2 or 3, got {other}"),
            ))
        }
    };
    let fluid = fluid(&raw.fluid, &root.key("fluid"), dimension, file)?;
    let walls = raw
        .walls
        .iter()
        .enumerate()
        .map(|(i, wall)| solid(wall, &root.key("walls").index(i), dimension, file))
        .collect::<Checked<Vec<_>>>()?;
    let wall_names = wall_names(&raw.walls, &root.key("walls"))?;
    let moving: Vec<bool> = raw.walls.iter().map(|w| w.body.is_some()).collect();
    let neighbours = super::body::Walls {
        names: &wall_names,
        solids: &walls,
        moving: &moving,
    };
    let bodies = raw
        .walls
        .iter()
        .zip(&walls)
        .enumerate()
        .map(|(i, (wall, solid))| {
            let path = root.key("walls").index(i).key("body");
            wall.body
                .as_ref()
                .map(|b| super::body::body(b, solid, &path, dimension, &neighbours))
                .transpose()
        })
        .collect::<Checked<Vec<_>>>()?;
    let no_domain = raw::Domain::default();
    let domain = domain(
        raw.domain.as_ref().unwrap_or(&no_domain),
        &root.key("domain"),
        dimension,
        &fluid,
        &walls,
    )?;
    let resolution = resolution(&raw.resolution, &root.key("resolution"))?;
    let simulate = simulate(&raw.simulate, &root.key("simulate"), dimension)?;
    let no_output = raw::Output::default();
    let output = output(
        raw.output.as_ref().unwrap_or(&no_output),
        &root.key("output"),
        dimension,
    )?;
    let post = raw
        .post
        .as_ref()
        .map(|p| super::post::post(p, &root.key("post"), dimension, &output))
        .transpose()?;
    // A misspelt body would only show at the post stage, after the simulation it needs.
    if let Some(body) = post.as_ref().and_then(|p| p.body.as_ref()) {
        if !wall_names.contains(body) {
            return Err(Issue::new(
                &root.key("post").key("body"),
                format!(
                    "expected one of the wall names ({}), got \"{body}\"",
                    wall_names.join(", ")
                ),
            ));
        }
    }
    let inflow = raw
        .inflow
        .as_ref()
        .map(|r| super::open::inflow(r, &root.key("inflow"), dimension, &domain))
        .transpose()?;
    let h = resolution.h_over_d0 * resolution.d0;
    let outflow = raw
        .outflow
        .as_ref()
        .map(|r| super::open::outflow(r, &root.key("outflow"), &domain, inflow.as_ref(), h))
        .transpose()?;
    Ok(model::Case {
        path: file.to_path_buf(),
        name: name(&raw.case, &root.key("case"))?,
        description: raw.description.clone().unwrap_or_default(),
        dimension,
        fluid,
        walls,
        wall_names,
        bodies,
        domain,
        resolution,
        simulate,
        output,
        post,
        inflow,
        outflow,
    })
}

fn fluid(raw: &raw::Fluid, path: &YamlPath, dim: usize, file: &Path) -> Checked<model::Fluid> {
    let at = |key: &str| path.key(key);
    let body_force = match &raw.body_force {
        Some(v) => vector(v, &at("body_force"), dim, Unit::Acceleration)?,
        None => vec![0.0; dim],
    };
    if raw.regions.is_empty() {
        return Err(Issue::new(
            &at("regions"),
            "expected at least one region of water, got an empty list",
        ));
    }
    let regions = raw
        .regions
        .iter()
        .enumerate()
        .map(|(i, region)| super::region::region(region, &at("regions").index(i), dim, file))
        .collect::<Checked<Vec<_>>>()?;
    Ok(model::Fluid {
        density: real_or(
            raw.density.as_ref(),
            1000.0,
            &at("density"),
            Range::POSITIVE,
            Unit::Density,
        )?,
        viscosity: real_or(
            raw.viscosity.as_ref(),
            1.0e-6,
            &at("viscosity"),
            Range::NON_NEGATIVE,
            Unit::Kinematic,
        )?,
        gravity: real_or(
            raw.gravity.as_ref(),
            9.81,
            &at("gravity"),
            Range::NON_NEGATIVE,
            Unit::Acceleration,
        )?,
        body_force,
        regions,
    })
}

/// `min` and `max` of a box, with `max > min` in every component.
pub fn bounds(
    min: &[raw::Num],
    max: &[raw::Num],
    path: &YamlPath,
    dim: usize,
) -> Checked<(Vec<f64>, Vec<f64>)> {
    let lo = vector(min, &path.key("min"), dim, Unit::Metre)?;
    let hi = vector(max, &path.key("max"), dim, Unit::Metre)?;
    if let Some(axis) = (0..dim).find(|&k| hi[k] <= lo[k]) {
        return Err(Issue::new(
            &path.key("max").index(axis),
            format!(
                "expected max > min in every component, got max {} <= min {}",
                hi[axis], lo[axis]
            ),
        ));
    }
    Ok((lo, hi))
}

/// Names of the simulate stage's own particle files (`fluid.pvd`, `walls.pvd`, `markers.vtu`):
/// a body named so would write its surfaces over them.
const RESERVED_NAMES: [&str; 3] = ["fluid", "walls", "markers"];

/// `walls[i].name` or `wall<i>`, unique among the walls and not one of [`RESERVED_NAMES`].
fn wall_names(raw: &[raw::Wall], path: &YamlPath) -> Checked<Vec<String>> {
    let mut seen = HashSet::new();
    let mut names = Vec::with_capacity(raw.len());
    for (i, wall) in raw.iter().enumerate() {
        let path = path.index(i).key("name");
        let name = match &wall.name {
            Some(given) => name(given, &path)?,
            None => format!("wall{i}"),
        };
        if RESERVED_NAMES.contains(&name.as_str()) {
            return Err(Issue::new(
                &path,
                format!(
                    "expected a name other than {}, the simulate stage's own files, got \"{name}\"",
                    RESERVED_NAMES.join(", ")
                ),
            ));
        }
        if !seen.insert(name.clone()) {
            return Err(Issue::new(
                &path,
                format!("expected a unique wall name, got \"{name}\" a second time"),
            ));
        }
        names.push(name);
    }
    Ok(names)
}

fn solid(raw: &raw::Wall, path: &YamlPath, dim: usize, file: &Path) -> Checked<model::Solid> {
    if let Some(mesh) = &raw.mesh {
        if raw.tank.is_some() || raw.r#box.is_some() || raw.plane.is_some() {
            return Err(Issue::new(
                path,
                "expected exactly one of: tank, box, plane, mesh",
            ));
        }
        return super::mesh::wall(mesh, &path.key("mesh"), dim, file).map(model::Solid::Mesh);
    }
    match (&raw.tank, &raw.r#box, &raw.plane) {
        (Some(tank), None, None) => {
            let (min, max) = bounds(&tank.min, &tank.max, &path.key("tank"), dim)?;
            let open_top = tank.open_top.unwrap_or(true);
            Ok(model::Solid::Tank { min, max, open_top })
        }
        (None, Some(solid), None) => {
            let (min, max) = bounds(&solid.min, &solid.max, &path.key("box"), dim)?;
            Ok(model::Solid::Box { min, max })
        }
        (None, None, Some(plane)) => {
            let path = path.key("plane");
            let point = vector(&plane.point, &path.key("point"), dim, Unit::Metre)?;
            let normal = vector(&plane.normal, &path.key("normal"), dim, Unit::Plain)?;
            let length = normal.iter().map(|x| x * x).sum::<f64>().sqrt();
            if length == 0.0 || !length.is_finite() {
                return Err(Issue::new(
                    &path.key("normal"),
                    "expected a nonzero vector, got zeros",
                ));
            }
            let normal = normal.iter().map(|x| x / length).collect();
            Ok(model::Solid::Plane { point, normal })
        }
        _ => Err(Issue::new(
            path,
            "expected exactly one of: tank, box, plane, mesh",
        )),
    }
}

fn resolution(raw: &raw::Resolution, path: &YamlPath) -> Checked<model::Resolution> {
    Ok(model::Resolution {
        d0: real(&raw.d0, &path.key("d0"), Range::POSITIVE, Unit::Metre)?,
        h_over_d0: real_or(
            raw.h_over_d0.as_ref(),
            1.5,
            &path.key("h_over_d0"),
            Range::closed(1.0, 3.0),
            Unit::Plain,
        )?,
        kernel: raw.kernel.unwrap_or(crate::kernel::KernelKind::WendlandC2),
    })
}

fn output(raw: &raw::Output, path: &YamlPath, dim: usize) -> Checked<model::Output> {
    let mut seen = HashSet::new();
    let gauges = raw
        .gauges
        .iter()
        .enumerate()
        .map(|(i, gauge)| {
            let path = path.key("gauges").index(i);
            let name = name(&gauge.name, &path.key("name"))?;
            if !seen.insert(name.clone()) {
                return Err(Issue::new(
                    &path.key("name"),
                    format!("expected a unique gauge name, got \"{name}\" a second time"),
                ));
            }
            let at = vector(&gauge.at, &path.key("at"), dim, Unit::Metre)?;
            Ok(model::Gauge {
                name,
                kind: gauge.kind,
                at,
            })
        })
        .collect::<Checked<Vec<_>>>()?;
    Ok(model::Output {
        frame_interval: real_or(
            raw.frame_interval.as_ref(),
            0.05,
            &path.key("frame_interval"),
            Range::NON_NEGATIVE,
            Unit::Second,
        )?,
        // 1 kHz: the paper's 15 Hz filter at flume scale needs many samples per period,
        // and a peak between frames was missed at the 50 Hz of frames.
        probe_interval: real_or(
            raw.probe_interval.as_ref(),
            1.0e-3,
            &path.key("probe_interval"),
            Range::NON_NEGATIVE,
            Unit::Second,
        )?,
        gauges,
    })
}
