//! Wall boundary conditions: the paper's virtual markers (§3, eqs. 5–16) and, for comparison,
//! conventional fixed dummy particles with Adami et al. (2012) extrapolation. Both give each wall
//! particle a velocity (for the viscous term and for the divergence) and a PPE row for its
//! pressure, which is an unknown of the same solve (implicit Neumann condition, DESIGN §2).

mod dummy;
mod marker;

pub use marker::{marker_accel, mirror_velocity};

use crate::config::model::BoundaryKind;
use crate::isph::wall_law::WallShear;
use crate::isph::{Neighborhood, Params};
use crate::particles::WallSet;
use crate::Vector;
use rayon::prelude::*;

/// A probe is dry when the fluid fills less than this fraction of the part of its support not
/// occupied by walls, Σ_f V W / (1 − Σ_w V W) (the sums are 1 for a full support); the wall
/// particle then gets zero (atmospheric) pressure; its velocity still comes from whatever fluid
/// it sees, so that the divergence next to a dry wall is not polluted by a velocity jump. A probe exactly at a
/// flat free surface has half of that part filled, so 0.5 separates probes below the surface
/// from probes above it, where a linear extrapolation of the water's pressure would give the
/// wall a spurious suction that pulls the water up the wall.
pub const DRY_FRACTION: f64 = 0.5;

/// One PPE row: sparse entries (column = index in fluid ∪ wall) and right-hand side.
pub type Row = (Vec<(u32, f64)>, f64);

/// Fluid-only Shepard average of `field` around the probe of wall `w` (None without fluid
/// neighbours), and whether the probe is wet (see DRY_FRACTION).
pub(crate) fn shepard_fluid<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    probe: &Vector<D>,
    w: usize,
    field: &[Vector<D>],
) -> (Option<Vector<D>>, bool) {
    let (mut sf, mut sw) = (0.0, 0.0);
    let mut acc = Vector::<D>::zeros();
    for &j in nb.walls.of(w) {
        let j = j as usize;
        let r = par.periodic.displacement(probe, &nb.all_pos[j]).norm();
        let wgt = par.volume * par.kernel.w(r);
        if nb.is_wall(j) {
            sw += wgt;
        } else {
            sf += wgt;
            acc += field[j] * wgt;
        }
    }
    let wet = sf > 0.0 && sf >= DRY_FRACTION * (1.0 - sw).max(0.0);
    ((sf > 0.0).then(|| acc / sf), wet)
}

/// Set each wall particle's velocities from the fluid velocity field around its probe (the
/// marker, eqs. 8–12; or, for dummy walls, the wall particle itself, Adami): the β-blend of
/// eq. 12 in the viscous term, the probe's own velocity in the divergence, and the dry flag.
pub fn update_velocities<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    walls: &mut WallSet<D>,
    fluid_vel: &[Vector<D>],
) {
    set_velocities(par, nb, walls, fluid_vel, true);
}

/// Only the divergence's wall velocities, from u*: the viscous ones stay those of uⁿ, which
/// the step's viscous term and its wall forces pair with uⁿ of the fluid (mirroring u*
/// instead gave a body at rest a viscous force of the order of ν ρ g Δt per wall particle).
pub fn update_divergence_velocities<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    walls: &mut WallSet<D>,
    fluid_vel: &[Vector<D>],
) {
    set_velocities(par, nb, walls, fluid_vel, false);
}

fn set_velocities<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    walls: &mut WallSet<D>,
    fluid_vel: &[Vector<D>],
    viscous: bool,
) {
    for (w, (vv, dry)) in probe_velocities(par, nb, walls, fluid_vel)
        .into_iter()
        .enumerate()
    {
        if viscous {
            walls.vel_visc[w] = mirrored(walls, w, &vv, par.beta);
            walls.dry[w] = dry;
        }
        walls.vel_div[w] = vv;
    }
}

/// Wall particle w's velocity in the viscous term from its probe's fluid velocity `vv`: the
/// β-blend of eq. 12 applied to the velocity relative to the wall.
fn mirrored<const D: usize>(walls: &WallSet<D>, w: usize, vv: &Vector<D>, beta: f64) -> Vector<D> {
    let uw = walls.wall_vel[w];
    uw + mirror_velocity(&(vv - uw), &walls.normal[w], beta)
}

/// The walls' slip-mirrored velocities (β = 1) from the fluid velocities at their probes:
/// what the SPS strain sees under the wall law (isph::wall_law).
pub fn slip_velocities<const D: usize>(walls: &WallSet<D>, probe: &[Vector<D>]) -> Vec<Vector<D>> {
    (0..walls.len())
        .map(|w| mirrored(walls, w, &probe[w], 1.0))
        .collect()
}

/// The viscous wall velocities that the fluid velocities `fluid_vel` give (eq. 12), without
/// storing them: the wall forces of a state pair its fluid velocities with these, not with the
/// ones the last step's viscous term used (mirrored from uⁿ while the fluid now holds uⁿ⁺¹:
/// a one-step lag that added F Δt-sized shear to a plate under an accelerating channel flow).
/// With the wall law on, also its shear of those velocities (isph::wall_law).
pub fn viscous_velocities<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    walls: &WallSet<D>,
    fluid_vel: &[Vector<D>],
) -> (Vec<Vector<D>>, Option<WallShear<D>>) {
    let probe: Vec<Vector<D>> = probe_velocities(par, nb, walls, fluid_vel)
        .into_iter()
        .map(|(vv, _)| vv)
        .collect();
    let vel = (0..walls.len())
        .map(|w| mirrored(walls, w, &probe[w], par.beta))
        .collect();
    let shear = crate::isph::wall_law::for_state(par, nb, walls, &probe, fluid_vel);
    (vel, shear)
}

/// The fluid velocity at each wall particle's probe (its own velocity without fluid around)
/// and whether the probe is dry.
fn probe_velocities<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    walls: &WallSet<D>,
    fluid_vel: &[Vector<D>],
) -> Vec<(Vector<D>, bool)> {
    let probes = match par.boundary {
        BoundaryKind::VirtualMarker => &walls.marker,
        BoundaryKind::Dummy => &walls.pos,
    };
    (0..walls.len())
        .into_par_iter()
        .map(|w| {
            let (vv, wet) = shepard_fluid(par, nb, &probes[w], w, fluid_vel);
            match vv {
                Some(vv) => {
                    let dry = match par.boundary {
                        BoundaryKind::VirtualMarker => !wet,
                        // A dummy probe is the wall particle, deep in the solid: its support is
                        // mostly wall and the padding beyond, so the markers' wet fraction does
                        // not apply; a dummy wall is dry only without any fluid neighbour.
                        BoundaryKind::Dummy => false,
                    };
                    (vv, dry)
                }
                None => (walls.wall_vel[w], true),
            }
        })
        .collect()
}

/// The PPE rows of the wall pressures (eq. 16 with the markers' f_v, or Adami).
pub fn pressure_rows<const D: usize>(
    par: &Params<D>,
    nb: &Neighborhood<D>,
    walls: &WallSet<D>,
) -> Vec<Row> {
    match par.boundary {
        BoundaryKind::VirtualMarker => marker::pressure_rows(par, nb, walls),
        BoundaryKind::Dummy => dummy::pressure_rows(par, nb, walls),
    }
}
