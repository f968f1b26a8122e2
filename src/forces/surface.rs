//! The surface integral F = −∮ p n̂ dA of the pressure at a solid's face, the cross-check of
//! the pair forces (DESIGN §2). The face pressure of wall particle w is the Neumann
//! extrapolation half-way to its marker, p_w + ρ₀ f_v·(x − x_w) at the face point x
//! (= p_v − dρ₀ f_v·n̂ there, eq. 16). Analytic solids are integrated on the wall lattice;
//! meshes and 2D sections at area-weighted surface samples (geometry::surface_samples), each
//! taking the Shepard mean of that extrapolation over the wall particles of its side that bear
//! the water (wet, or dry and pressed: `WallSet::bears`).

use crate::geometry::{surface_samples, Shape, Solids, SurfaceSample};
use crate::isph::{moment, Params};
use crate::neighbors::CellGrid;
use crate::particles::WallSet;
use crate::Vector;

/// A surface sample and the wall particles that can give its pressure: those of its solid,
/// on its side (a thin plate's other face has the opposite normal), within the support.
struct Sampled<const D: usize> {
    sample: SurfaceSample<D>,
    /// A boxed slice: a collected Vec kept 40 % spare capacity (girder_real_voxelize_3d's
    /// 10⁷ samples held 4.8·10⁸ neighbours in room for 6.7·10⁸).
    near: Box<[u32]>,
}

/// Surface samples of every mesh solid with their wall neighbours, made once: the walls are
/// fixed (issue 6 moves them).
pub struct SurfaceIntegral<const D: usize> {
    samples: Vec<Option<Vec<Sampled<D>>>>,
}

impl<const D: usize> SurfaceIntegral<D> {
    /// Samples d₀/2 apart, so every sample has first-layer wall particles within the support.
    pub fn new(par: &Params<D>, solids: &Solids<D>, walls: &WallSet<D>) -> Self {
        let grid = CellGrid::new(&walls.pos, par.radius, &par.periodic);
        let mut found = Vec::new();
        let samples = solids
            .shapes
            .iter()
            .enumerate()
            .map(|(body, shape)| {
                let samples = surface_samples(shape, 0.5 * par.d0)?;
                let with_walls = samples
                    .into_iter()
                    .map(|sample| {
                        // neighbors_into appends: without the clear every sample kept the walls
                        // of all the samples before it (the same walls again where they
                        // overlap), and `check` of the 3D real girder needed over 23 GB.
                        found.clear();
                        grid.neighbors_into(&sample.x, &mut found);
                        let near = found
                            .iter()
                            .copied()
                            .filter(|&k| {
                                let k = k as usize;
                                walls.solid[k] as usize == body
                                    && walls.normal[k].dot(&sample.normal) > 0.0
                            })
                            .collect();
                        Sampled { sample, near }
                    })
                    .collect();
                Some(with_walls)
            })
            .collect();
        SurfaceIntegral { samples }
    }

    /// (force, moment about `centre`) on solid `body`.
    pub fn force(
        &self,
        par: &Params<D>,
        solids: &Solids<D>,
        walls: &WallSet<D>,
        body: u16,
        centre: &Vector<D>,
    ) -> (Vector<D>, [f64; 3]) {
        let mut f = Vector::<D>::zeros();
        let mut m = [0.0; 3];
        let mut add = |x: Vector<D>, df: Vector<D>| {
            f += df;
            let dm = moment(&(x - centre), &df);
            (0..3).for_each(|k| m[k] += dm[k]);
        };
        match &self.samples[body as usize] {
            Some(samples) => sampled(par, walls, samples, &mut add),
            None => lattice(par, solids, walls, body, &mut add),
        }
        (f, m)
    }
}

/// p at the face point x from wall particle k: the Neumann extrapolation of eq. 16.
fn face_pressure<const D: usize>(par: &Params<D>, w: &WallSet<D>, k: usize, x: &Vector<D>) -> f64 {
    w.p[k] + par.rho0 * w.f_marker[k].dot(&(x - w.pos[k]))
}

fn sampled<const D: usize>(
    par: &Params<D>,
    w: &WallSet<D>,
    samples: &[Sampled<D>],
    add: &mut impl FnMut(Vector<D>, Vector<D>),
) {
    for Sampled { sample: s, near } in samples {
        // Those that bear the water, as in the corrector's gradient; the others stand for
        // air, p = 0.
        let bearing = near
            .iter()
            .map(|&k| k as usize)
            .filter(|&k| w.bears(k, par.bear_hold));
        if let Some(p) = face_pressure_mean(par, w, &s.x, bearing) {
            add(s.x, -s.normal * (p * s.area));
        }
    }
}

/// The Shepard mean, with kernel weights on the distance to x, of the face pressure at x
/// extrapolated from each of the wall particles `near`; None when there are none (air).
pub fn face_pressure_mean<const D: usize>(
    par: &Params<D>,
    w: &WallSet<D>,
    x: &Vector<D>,
    near: impl Iterator<Item = usize>,
) -> Option<f64> {
    let (mut sum, mut weight) = (0.0, 0.0);
    for k in near {
        let wk = par.kernel.w(par.periodic.displacement(x, &w.pos[k]).norm());
        sum += wk * face_pressure(par, w, k, x);
        weight += wk;
    }
    (weight > 0.0).then(|| sum / weight)
}

/// Flat faces of boxes and tanks: each first-layer wall particle (less than d₀ behind a face,
/// measured along the face's axis) stands for an area d₀^(D−1) of that face at the face point
/// straight in front of it (a particle in a box's corner for both faces); under an inclined
/// plane every wall particle less than d₀ deep for the area d₀^(D−1) at its face point. On
/// the lattice the first layer lies d₀/2 behind each face; a face off it (Yeh & Petroff's
/// column at d₀ = 0.04, faces at 22.5 d₀) has its first layer elsewhere in (0, d₀), where
/// the former test for d₀/2 found no face point and the column read a force of exactly 0.
fn lattice<const D: usize>(
    par: &Params<D>,
    solids: &Solids<D>,
    w: &WallSet<D>,
    body: u16,
    add: &mut impl FnMut(Vector<D>, Vector<D>),
) {
    let d0 = par.d0;
    let area = d0.powi(D as i32 - 1);
    let on_face = |x: Vector<D>| {
        solids
            .distance(&x)
            .is_some_and(|(s, _, _)| s.abs() < 1e-9 * d0)
    };
    // The faces along each axis: (coordinate, direction into the fluid).
    let faces = |axis: usize| match &solids.shapes[body as usize] {
        Shape::Box { lo, hi } => [(lo[axis], -1.0), (hi[axis], 1.0)],
        Shape::Tank { lo, hi } => [(lo[axis], 1.0), (hi[axis], -1.0)],
        _ => [(f64::NAN, 0.0); 2],
    };
    let plane = matches!(solids.shapes[body as usize], Shape::Plane { .. });
    // A layer exactly on a face (voxelize::in_solid makes such a row walls) is the first.
    let first = -1e-9 * d0..d0 * (1.0 - 1e-9);
    for k in (0..w.len()).filter(|&k| w.solid[k] == body) {
        if plane {
            // Under an inclined plane the lattice points with 0 < d < d₀ are d₀^(D−1)-dense
            // per unit area.
            let face = w.pos[k] + w.normal[k] * w.dist[k];
            if w.dist[k] < d0 && on_face(face) {
                add(
                    face,
                    -w.normal[k] * (face_pressure(par, w, k, &face) * area),
                );
            }
            continue;
        }
        for axis in 0..D {
            for (at, sign) in faces(axis) {
                if !first.contains(&(sign * (at - w.pos[k][axis]))) {
                    continue;
                }
                let mut e = Vector::<D>::zeros();
                e[axis] = sign;
                let mut face = w.pos[k];
                face[axis] = at;
                // The face point, with fluid lattice d₀/2 beyond it.
                if on_face(face)
                    && solids
                        .distance(&(face + e * (0.5 * d0)))
                        .is_some_and(|(s, _, _)| s > 0.0)
                {
                    add(face, -e * (face_pressure(par, w, k, &face) * area));
                }
            }
        }
    }
}
