//! The voxelize stage: solids to wall particles with virtual markers, once. Writes under
//! `outputs/<case>/voxelize/`: `particles.bin` (fluid and wall particles, see
//! [`crate::io::particles_file`]), `walls.vtu` (normal, distance, solid = body id, side tag),
//! `markers.vtu`, `surface_<k>.vtp` for each mesh solid k, and `voxelize.json` (counts per
//! set, memory estimate, mass properties from the mesh and from the particles, every warning).
//!
//! The simulate stage starts from `particles.bin` when this stage's run is complete and
//! current (see [`super::handoff`]).

use crate::config::model::{Case, Solid};
use crate::geometry::{mass, SectionMass, Shape};
use crate::io::{self, IoError};
use crate::isph::Params;
use crate::scenario::{self, SetupError};
use crate::voxelize::{self, advice, Lattice};
use crate::Vector;
use serde_json::{json, Value};
use std::path::Path;
use std::time::Instant;

#[derive(Debug, thiserror::Error)]
pub enum VoxelizeError {
    #[error(transparent)]
    Setup(#[from] SetupError),
    #[error(transparent)]
    Io(#[from] IoError),
}

fn json_mass(m: &mass::MassProperties) -> Value {
    json!({"volume_m3": m.volume, "mass_kg": m.mass, "centre_m": m.centre, "inertia_kg_m2": m.inertia})
}

/// Mesh vs particles for one mesh solid: the particle estimate fills the solid on the case
/// lattice (a shell solid is not filled by the stage, so it is filled here for the comparison).
fn mass_report<const D: usize>(case: &Case, k: usize, lattice: &Lattice<D>) -> Option<Value> {
    let Solid::Mesh(m) = &case.walls[k] else {
        return None;
    };
    let shape = Shape::<D>::from_config(&case.walls[k]);
    let d0 = case.resolution.d0;
    let pad = |v: &[f64]| Vector::<D>::from_fn(|i, _| v[i]);
    let (lo, hi) = m.geometry.bounds(D);
    let (lo, hi) = (pad(&lo), pad(&hi));
    let inside = voxelize::filled(&shape, lattice, &(lo.add_scalar(-d0)), &(hi.add_scalar(d0)));
    if let (2, Some(section)) = (D, &m.geometry.section) {
        let exact = section.mass_properties(m.density);
        let cells: Vec<[f64; 2]> = inside.iter().map(|p| [p[0], p[D - 1]]).collect();
        let sum = SectionMass::of_cells(&cells, d0, m.density);
        let per_depth = |s: &SectionMass| {
            json!({"area_m2": s.area, "mass_kg_per_m": s.mass_per_depth, "centre_xz_m": s.centre,
            "inertia_y_kg_m2_per_m": s.inertia_y_per_depth})
        };
        return Some(
            json!({"walls_index": k, "file": m.geometry.file.display().to_string(), "density_kg_m3": m.density,
            "section": {"mesh": per_depth(&exact), "particles": per_depth(&sum)},
            "relative_difference_mass": (sum.mass_per_depth - exact.mass_per_depth) / exact.mass_per_depth}),
        );
    }
    let exact = m.geometry.solid.mass_properties(m.density);
    let points: Vec<[f64; 3]> = inside.iter().map(|p| [p[0], p[1], p[2]]).collect();
    let sum = mass::point_mass_properties(&points, d0, m.density);
    Some(
        json!({"walls_index": k, "file": m.geometry.file.display().to_string(), "density_kg_m3": m.density,
        "mesh": json_mass(&exact), "particles": json_mass(&sum),
        "relative_difference_mass": (sum.mass - exact.mass) / exact.mass}),
    )
}

/// What the stage made.
pub struct Summary {
    pub fluid: usize,
    pub walls: usize,
    pub seconds: f64,
    pub warnings: Vec<String>,
}

/// Run the voxelize stage of `case` into `dir`.
pub fn run<const D: usize>(case: &Case, dir: &Path) -> Result<Summary, VoxelizeError> {
    let start = Instant::now();
    let par = Params::<D>::from_case(case);
    let (fluid, walls, setup) = scenario::build::<D>(case, par.radius)?;
    let seconds = start.elapsed().as_secs_f64();
    let lattice = scenario::lattice::<D>(case);
    let masses: Vec<Value> = (0..case.walls.len())
        .filter_map(|k| mass_report::<D>(case, k, &lattice))
        .collect();
    let mass_seconds = start.elapsed().as_secs_f64() - seconds;
    crate::stages::prepare(dir, |name| {
        name.starts_with("surface_") && name.ends_with(".vtp")
    })?;
    io::particles_file::write(&dir.join(super::handoff::PARTICLES), &fluid, &walls)?;
    io::write_vtu(&dir.join("walls.vtu"), &walls.point_cloud())?;
    io::write_vtu(&dir.join("markers.vtu"), &walls.marker_cloud())?;
    for (k, w) in case.walls.iter().enumerate() {
        if let Solid::Mesh(m) = w {
            io::write_vtp(
                &dir.join(format!("surface_{k}.vtp")),
                &m.geometry.solid.mesh,
            )?;
        }
    }
    let write_seconds = start.elapsed().as_secs_f64() - seconds - mass_seconds;
    let per_solid: Vec<usize> = (0..case.walls.len())
        .map(|k| walls.solid.iter().filter(|&&s| s as usize == k).count())
        .collect();
    let (advice, warnings) = advice::advice(case);
    // Stored per particle while simulating: see check.rs; here the particle file's own size.
    let ghosts = walls.ghost.iter().filter(|&&g| g).count();
    let bytes = (fluid.len() * (2 * D + 1) * 8
        + walls.len() * ((2 * D + 1) * 8 + 7)
        + ghosts * (D + 5) * 8) as f64;
    let report = json!({
        "case": case.path.display().to_string(),
        "dimension": D, "d0_m": case.resolution.d0, "kernel_support_m": par.radius,
        "counts": {"fluid": fluid.len(), "walls": walls.len(), "walls_per_solid": per_solid,
                   "ghosts_behind_thin_parts": ghosts, "dropped_next_to_walls": setup.dropped},
        "memory_estimate_mb": {"particle_file": bytes / 1e6},
        "seconds": {"particles": seconds, "mass_comparison": mass_seconds, "writing": write_seconds},
        "mass_properties": masses,
        "resolution": advice,
        "warnings": warnings,
    });
    io::write_atomic(
        &dir.join("voxelize.json"),
        serde_json::to_string_pretty(&report)
            .unwrap_or_default()
            .as_bytes(),
    )?;
    Ok(Summary {
        fluid: fluid.len(),
        walls: walls.len(),
        seconds,
        warnings,
    })
}
