//! Initial scene: fluid particles on the case lattice inside the water regions (boxes, or the
//! inside of a closed mesh: signed distance < 0), and wall
//! particles on the same lattice inside the solids (paper §3.1: "wall particle is placed on a
//! grid-like structure with equally spaced in a solid boundary"), as many layers as the kernel
//! support needs, each with its distance, normal and virtual marker.

pub mod flow;
pub mod inflow;
pub mod outflow;

use crate::config::model::Case;
use crate::geometry::{Shape, Solids};
use crate::particles::{FluidSet, WallSet};
use crate::voxelize::{self, Lattice};
use crate::Vector;
use std::collections::HashSet;

#[derive(Debug, thiserror::Error)]
#[error("{file}: {message}")]
pub struct SetupError {
    pub file: String,
    pub message: String,
}

/// What set-up made, for the summary and `washout check`.
#[derive(Debug, Clone, Default)]
pub struct SetupReport {
    pub fluid: usize,
    pub walls: usize,
    /// Region lattice points dropped because they lie inside a solid (carving regions): every
    /// lattice point is either fluid (s ≥ 0) or wall (s < 0), so a staircase under an inclined
    /// wall leaves no gap — a gap of up to d₀/2 had made the fluid along a 30° floor sparse
    /// enough (ρ*/ρ_ref ≈ 0.8) to be flagged as free surface, and the tank blew up.
    pub dropped: usize,
}

/// The case lattice: spacing d₀, origin at the first region's lower corner (or the domain's).
pub fn lattice<const D: usize>(case: &Case) -> Lattice<D> {
    let v = |c: &[f64]| Vector::<D>::from_iterator(c.iter().copied());
    let origin = case
        .fluid
        .regions
        .first()
        .map(|r| v(&r.min))
        .unwrap_or_else(|| v(&case.domain.min));
    Lattice {
        origin,
        d0: case.resolution.d0,
    }
}

/// Build the initial particle sets of a case.
pub fn build<const D: usize>(
    case: &Case,
    support: f64,
) -> Result<(FluidSet<D>, WallSet<D>, SetupReport), SetupError> {
    let err = |message: String| SetupError {
        file: case.path.display().to_string(),
        message,
    };
    let v = |c: &[f64]| Vector::<D>::from_iterator(c.iter().copied());
    let d0 = case.resolution.d0;
    let lattice = lattice::<D>(case);
    let origin = lattice.origin;
    let solids = Solids::<D>::from_config(&case.walls, &case.bodies);
    let (dlo, dhi) = (v(&case.domain.min), v(&case.domain.max));
    for &a in &case.domain.periodic {
        let cells = (dhi[a] - dlo[a]) / d0;
        if (cells - cells.round()).abs() > 1e-6 || (dlo[a] - origin[a]) / d0 % 1.0 > 1e-6 {
            return Err(err(format!(
                "domain: the periodic length along axis {a} ({}) must be a whole number of \
                 resolution.d0 = {d0}, with the bounds on the particle lattice",
                dhi[a] - dlo[a]
            )));
        }
    }
    let mut report = SetupReport::default();
    let mut fluid = FluidSet::<D>::default();
    let mut seen = HashSet::new();
    let tol = 1e-9 * d0;
    for (ri, region) in case.fluid.regions.iter().enumerate() {
        let vel = v(&region.velocity);
        let within = region.mesh.as_ref().map(Shape::<D>::from_mesh);
        for idx in lattice.points_in(&v(&region.min), &v(&region.max)) {
            let x = lattice.point(&idx);
            if within.as_ref().is_some_and(|m| m.distance(&x).0 >= 0.0) {
                continue;
            }
            if !seen.insert(idx) {
                continue;
            }
            if let Some((s, _, k)) = solids.distance(&x) {
                if s < -tol && !region.carve {
                    return Err(err(format!(
                        "fluid.regions[{ri}] overlaps walls[{k}]: the point {:?} lies {:.3e} m \
                         inside the solid; move the region clear of the wall, or set \
                         `carve: true` on the region to fill around the solids",
                        x.as_slice(),
                        -s
                    )));
                }
                if voxelize::in_solid(s, d0) {
                    report.dropped += 1;
                    continue;
                }
            }
            fluid.push(x, vel, case.fluid.density);
        }
    }
    // Only the geometry of the buffer is used here; its pressure scale comes with Params.
    if let Some(buffer) = inflow::Buffer::<D>::from_case(case, &lattice, support, 0.0, 0.0) {
        fill_buffer(&buffer, &lattice, &solids, &mut seen, &mut fluid, case).map_err(err)?;
    }
    if fluid.is_empty() {
        return Err(err("fluid.regions: no fluid particle lies in the regions clear of the walls; check the region boxes against resolution.d0".into()));
    }
    // Walls on the lattice over the domain padded by one support on non-periodic axes.
    let mut lo = dlo;
    let mut hi = dhi;
    for k in 0..D {
        if !case.domain.periodic.contains(&k) {
            lo[k] -= support;
            hi[k] += support;
        }
    }
    let walls: WallSet<D> = voxelize::walls(&solids, &lattice, &lo, &hi, support);
    report.fluid = fluid.len();
    report.walls = walls.len();
    Ok((fluid, walls, report))
}

/// The inflow buffer's water (up to its depth, at the imposed velocity) where the regions left
/// none; the buffer's cross-section must be whole lattice rows so that it delivers U h_in.
fn fill_buffer<const D: usize>(
    buffer: &inflow::Buffer<D>,
    lattice: &Lattice<D>,
    solids: &Solids<D>,
    seen: &mut HashSet<[i64; 3]>,
    fluid: &mut FluidSet<D>,
    case: &Case,
) -> Result<(), String> {
    let d0 = case.resolution.d0;
    if buffer.supports_long() < 2.0 - 1e-9 {
        return Err(format!(
            "inflow: the buffer is {} m long, {:.2} kernel supports; it needs at least 2 \
             ({} m): one of hydrostatic rows closing it upstream, then fluid rows at the imposed \
             velocity; move inflow.max x downstream",
            buffer.hi[0] - buffer.lo[0],
            buffer.supports_long(),
            2.0 * (buffer.dirichlet_end - buffer.lo[0])
        ));
    }
    if (buffer.section - buffer.expected_section).abs() > 1e-6 * buffer.expected_section {
        return Err(format!(
            "inflow: the buffer's cross-section holds {} lattice points ({} of water), not the \
             depth{} ({}): put inflow.min, the depth{} on the particle lattice of \
             resolution.d0 = {d0} (origin {:?}, the first region's lower corner)",
            buffer.layer.len(),
            buffer.section,
            if D == 3 { " × width" } else { "" },
            buffer.expected_section,
            if D == 3 { " and the y extent" } else { "" },
            lattice.origin.as_slice()
        ));
    }
    for idx in &buffer.fill {
        let x = lattice.point(idx);
        if solids
            .distance(&x)
            .is_some_and(|(s, _, _)| voxelize::in_solid(s, d0))
            || !seen.insert(*idx)
        {
            continue;
        }
        fluid.push(x, buffer.velocity, case.fluid.density);
    }
    Ok(())
}
