//! The pressure load of a moving body as the surface integral −∮ p n̂ dA at its face (DESIGN
//! §2; forces::SurfaceIntegral for fixed solids), with the samples fixed in the body frame and
//! carried by its pose. The face pressure of wall particle w at a face point x is the Neumann
//! extrapolation of eq. 16 for a moving wall, p_w + ρ₀ (f_v − a_w)·(x − x_w).
//!
//! Why not the symmetric pair forces of `isph::wall_forces`: on a box turned against the fluid
//! lattice their sum over a corner is not the integral of a linear pressure field, and the
//! difference grows with the angle. Summed per group on the spun pivoted box (d₀ = 0.02), the
//! hydrostatic part of the pressure alone gave the corner particles a moment of +2.0 N·m/m at
//! 0.012 rad, driving the turn (a negative stiffness of ≈ 170 N·m/m per rad on a pivot that
//! has none). The surface integral is exact for a linear pressure at any angle: the marker's
//! interpolation is first-order exact (boundary/marker.rs), so is each wall particle's
//! extrapolation to the face, and the samples are midpoints of equal parts of each face.

use super::Link;
use crate::config::model::Solid;
use crate::geometry::{surface_samples, Shape, SurfaceSample};
use crate::isph::{moment, Params};
use crate::particles::WallSet;
use crate::rigid::{Placement, RigidSystem};
use crate::Vector;

/// A point of the body's face in the body frame (offset from the centre of mass at set-up),
/// its outward normal, the length (2D) or area it stands for, and the wall particles whose
/// extrapolations give its pressure.
#[derive(Debug, Clone)]
pub(crate) struct FaceSample<const D: usize> {
    pub(crate) x: Vector<D>,
    pub(crate) normal: Vector<D>,
    pub(crate) area: f64,
    pub(crate) near: Vec<usize>,
}

/// The face samples of a body's solid at set-up (walls at the initial pose, `x0` the centre
/// of mass): at most d₀/2 apart, a box's at the midpoints of equal parts of each face, a mesh's
/// or section's area-weighted (geometry::surface_samples); each with the body's wall particles
/// on its side (n̂_w·n̂ > 0) within `radius`. Not the wall lattice, as forces::surface does for
/// fixed boxes: where a face lies on lattice points (a box from z = 0.35 at d₀ = 0.02) no wall
/// particle is d₀/2 behind it, and the floating box's bottom got no samples at all.
pub(crate) fn face_samples<const D: usize>(
    solid: &Solid,
    walls: &WallSet<D>,
    particles: &[usize],
    x0: &Vector<D>,
    d0: f64,
    radius: f64,
) -> Vec<FaceSample<D>> {
    let shape = Shape::<D>::from_config(solid);
    let samples = match &shape {
        Shape::Box { lo, hi } => box_samples(lo, hi, 0.5 * d0),
        _ => surface_samples(&shape, 0.5 * d0).unwrap_or_default(),
    };
    samples
        .into_iter()
        .map(|s| FaceSample {
            x: s.x - x0,
            normal: s.normal,
            area: s.area,
            near: particles
                .iter()
                .copied()
                .filter(|&k| {
                    (walls.pos[k] - s.x).norm() < radius && walls.normal[k].dot(&s.normal) > 0.0
                })
                .collect(),
        })
        .collect()
}

/// Midpoints of the cells of each face of the box [lo, hi], the cells equal and at most
/// `spacing` across, with the outward normal and the cell's length (2D) or area.
fn box_samples<const D: usize>(
    lo: &Vector<D>,
    hi: &Vector<D>,
    spacing: f64,
) -> Vec<SurfaceSample<D>> {
    let cells: Vector<D> = (hi - lo).map(|l| (l / spacing).ceil().max(1.0));
    let size = (hi - lo).component_div(&cells);
    let mut out = Vec::new();
    for axis in 0..D {
        let count: usize = (0..D)
            .filter(|&b| b != axis)
            .map(|b| cells[b] as usize)
            .product();
        let area: f64 = (0..D).filter(|&b| b != axis).map(|b| size[b]).product();
        for sign in [-1.0, 1.0] {
            for mut c in 0..count {
                let mut x = Vector::<D>::zeros();
                x[axis] = if sign < 0.0 { lo[axis] } else { hi[axis] };
                for b in (0..D).filter(|&b| b != axis) {
                    let n = cells[b] as usize;
                    x[b] = lo[b] + ((c % n) as f64 + 0.5) * size[b];
                    c /= n;
                }
                let mut normal = Vector::<D>::zeros();
                normal[axis] = sign;
                out.push(SurfaceSample { x, normal, area });
            }
        }
    }
    out
}

/// (−∮ p n̂ dA, its moment about the centre of mass) of a body at its pose; `p_wall` holds the
/// wall pressures of the current iterate. A sample's pressure is the Shepard mean of its wall
/// particles' extrapolations, over those with a wet marker (none: air or the water's first
/// droplets, whose load the dry walls' pressure pairs carry, isph::step; counting the dry walls
/// that bear the water here gave the real girder 1.6 MN/m in one step as a surge's spray
/// touched its flange: a dry wall's Neumann jump holds one droplet off it, and the integral
/// spreads that pressure over the whole face sample), and not below zero: at the water line the wet particles below a sample extrapolate
/// the hydrostatic gradient above the surface into a suction (the floating box at d₀ = 0.02
/// then rolled to 0.03 rad in 3 s and growing; clamped, at most 4·10⁻³ rad).
pub(crate) fn surface_load<const D: usize>(
    par: &Params<D>,
    link: &Link<D>,
    system: &RigidSystem<D>,
    walls: &WallSet<D>,
    p_wall: &[f64],
) -> (Vector<D>, [f64; 3]) {
    let pose = Placement::of(&system.body);
    let mut f = Vector::<D>::zeros();
    let mut m = [0.0; 3];
    for s in &link.faces {
        let x = pose.world_point(&s.x);
        let (mut sum, mut weight) = (0.0, 0.0);
        for &k in s.near.iter().filter(|&&k| !walls.dry[k]) {
            let wk = par.kernel.w((x - walls.pos[k]).norm());
            let f_rel = walls.f_marker[k] - walls.wall_acc[k];
            sum += wk * (p_wall[k] + par.rho0 * f_rel.dot(&(x - walls.pos[k])));
            weight += wk;
        }
        if weight > 0.0 {
            let p = (sum / weight).max(0.0);
            let df = -(pose.rotation * s.normal) * (p * s.area);
            f += df;
            let dm = moment(&(x - system.body.position), &df);
            (0..3).for_each(|k| m[k] += dm[k]);
        }
    }
    (f, m)
}
