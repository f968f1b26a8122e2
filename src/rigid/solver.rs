//! Support reactions as a velocity-level complementarity problem, solved by projected
//! Gauss–Seidel over constraint rows ("sequential impulses": E. Catto, "Iterative dynamics
//! with temporal coherence", GDC 2005; the time-stepping of D. Stewart and J. Trinkle,
//! Int. J. Numer. Meth. Eng. 39 (1996) 2673; M. Anitescu and F. Potra, Nonlinear Dynamics 14
//! (1997) 231, for the friction cone at the velocity level).
//!
//! After the kick, impulses λ are found such that, at the end of the step,
//! - a contact's normal velocity reaches its target (0 at contact) with λ_n ≥ 0, or is faster
//!   with λ_n = 0 (compression only; restitution 0: bearings and the ground absorb the impact);
//! - its tangential velocity is zero with |λ_t| ≤ μ λ_n (stick), or |λ_t| = μ λ_n opposing it
//!   (slip): the Coulomb law exactly, with no regularisation, so the stick–slip threshold is
//!   where the statics puts it;
//! - an anchor's point velocity is zero (plus the drift correction below), any λ.
//!
//! Two rules pick one solution where the statics leave the split between supports open:
//! - **contacts first**: the anchors' impulses are found in an outer loop, each of its updates
//!   followed by the contacts' Gauss–Seidel to convergence, and they start from zero every
//!   step. An anchor then carries only what the bearings cannot: no compression (the bearing
//!   takes it), shear only beyond μN (a bolt in an oversized hole engages when the bearing
//!   slips): the resistance F ≤ μN + Σ C of the design codes. An outer update uses the free
//!   body's response, which overestimates the response of the supported body, so the outer
//!   loop is under-relaxed (it converged in every test, in under 30 updates);
//! - **anchors share as equal springs**: all anchor rows are one block, updated with the
//!   pseudo-inverse of their J M⁻¹ Jᵀ. Each update lies in the range of J, so the accumulated
//!   impulses are the minimum-norm split — the one equally stiff elastic anchors give — where
//!   plain Gauss–Seidel would load the first anchor it visits with everything.

use super::body::RigidBody;
use super::frame::{lift, project};
use super::supports::{Plane, Support, SupportKind, Touch};
use crate::Vector;
use nalgebra::{DMatrix, DVector, Vector3};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverSettings {
    /// Sweeps at most per solve (contact sweeps and anchor updates together).
    pub max_iterations: u32,
    /// Converged when no row's velocity changes by more than this in a sweep (m/s).
    pub tolerance: f64,
    /// Fraction of a penetration or anchor drift removed per step.
    pub baumgarte: f64,
    /// Gaps, penetrations and drifts below this are taken as exact contact (m).
    pub slop: f64,
}

impl Default for SolverSettings {
    fn default() -> Self {
        SolverSettings {
            max_iterations: 1000,
            tolerance: 1e-12,
            baumgarte: 0.2,
            slop: 1e-9,
        }
    }
}

impl SolverSettings {
    /// The part of a gap or drift `e` a row removes in one step: `fraction` of it beyond the
    /// slop, none within. Without the dead band, round-off gaps (10⁻¹⁴ m) become velocity
    /// targets (10⁻¹¹ m/s) that contradict the zero target of a friction row holding the same
    /// motion, and Gauss–Seidel trades load between the two instead of converging.
    fn correction(&self, e: f64, fraction: f64) -> f64 {
        fraction * (e - e.clamp(-self.slop, self.slop))
    }
}

/// How a solve went.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolveReport {
    pub iterations: u32,
    /// The largest row velocity change of the last sweep (m/s).
    pub residual: f64,
    /// Whether the residual reached the tolerance within the sweeps allowed.
    pub converged: bool,
}

/// One scalar constraint of support `support`: impulse λ along the unit `dir` at the world
/// offset `r`.
struct Row<const D: usize> {
    support: usize,
    dir: Vector<D>,
    r: Vector<D>,
    /// The effective mass 1 / (J M⁻¹ Jᵀ).
    mass: f64,
    target: f64,
    lambda: f64,
}

impl<const D: usize> Row<D> {
    fn new(body: &RigidBody<D>, support: usize, r: Vector<D>, dir: Vector<D>) -> Self {
        Row {
            support,
            mass: 1.0 / body.coupling((&r, &dir), (&r, &dir)),
            dir,
            r,
            target: 0.0,
            lambda: 0.0,
        }
    }

    /// How far the row's velocity is from its target.
    fn error(&self, body: &RigidBody<D>) -> f64 {
        self.target - body.velocity_at(&self.r).dot(&self.dir)
    }

    /// The accumulated impulse that would bring this row's velocity to its target.
    fn wanted(&self, body: &RigidBody<D>) -> f64 {
        self.lambda + self.error(body) * self.mass
    }

    /// Sets the accumulated impulse to `lambda`; returns the velocity change it made.
    fn set(&mut self, body: &mut RigidBody<D>, lambda: f64) -> f64 {
        let d = lambda - self.lambda;
        body.apply_impulse(&self.r, &(self.dir * d));
        self.lambda = lambda;
        (d / self.mass).abs()
    }

    fn impulse(&self) -> Vector<D> {
        self.dir * self.lambda
    }
}

enum Block<const D: usize> {
    Contact {
        normal: Row<D>,
        tangents: Vec<Row<D>>,
        mu: f64,
    },
    /// Every anchor row, with (J M⁻¹ Jᵀ) and its pseudo-inverse.
    Anchors {
        rows: Vec<Row<D>>,
        coupling: DMatrix<f64>,
        inverse: DMatrix<f64>,
    },
}

impl<const D: usize> Block<D> {
    fn rows(&self) -> impl Iterator<Item = &Row<D>> {
        let (first, rest) = match self {
            Block::Contact {
                normal, tangents, ..
            } => (Some(normal), tangents.as_slice()),
            Block::Anchors { rows, .. } => (None, rows.as_slice()),
        };
        first.into_iter().chain(rest)
    }

    /// The Gauss–Seidel update of a contact's normal row, or of all anchor rows; returns the
    /// largest velocity change.
    fn sweep_normal(&mut self, body: &mut RigidBody<D>) -> f64 {
        match self {
            Block::Contact { normal, .. } => {
                let wanted = normal.wanted(body).max(0.0);
                normal.set(body, wanted)
            }
            Block::Anchors {
                rows,
                coupling,
                inverse,
            } => {
                let error = DVector::from_iterator(rows.len(), rows.iter().map(|r| r.error(body)));
                let step = &*inverse * error;
                for (row, d) in rows.iter_mut().zip(step.iter()) {
                    row.set(body, row.lambda + d);
                }
                (&*coupling * step).amax()
            }
        }
    }

    /// The update of a contact's friction rows, projected onto its disk.
    fn sweep_friction(&mut self, body: &mut RigidBody<D>) -> f64 {
        let Block::Contact {
            normal,
            tangents,
            mu,
        } = self
        else {
            return 0.0;
        };
        let wanted: Vec<f64> = tangents.iter().map(|t| t.wanted(body)).collect();
        let scale = cone_scale(&wanted, *mu * normal.lambda);
        tangents
            .iter_mut()
            .zip(wanted)
            .fold(0.0, |change, (t, w)| change.max(t.set(body, w * scale)))
    }
}

/// The factor that projects a tangential impulse onto the friction disk of radius `limit`.
fn cone_scale(tangential: &[f64], limit: f64) -> f64 {
    let norm = tangential.iter().map(|t| t * t).sum::<f64>().sqrt();
    if norm > limit {
        limit / norm
    } else {
        1.0
    }
}

/// D − 1 unit vectors orthogonal to the unit `n` and to each other.
fn tangents<const D: usize>(n: &Vector<D>) -> Vec<Vector<D>> {
    let n3 = lift(n);
    match D {
        2 => vec![project(&n3.cross(&Vector3::y()))],
        _ => {
            let a = if n3.x.abs() < 0.6 {
                Vector3::x()
            } else {
                Vector3::y()
            };
            let t1 = n3.cross(&a).normalize();
            vec![project(&t1), project(&n3.cross(&t1))]
        }
    }
}

fn unit<const D: usize>(k: usize) -> Vector<D> {
    let mut e = Vector::zeros();
    e[k] = 1.0;
    e
}

/// The rows of contact `k`, warm-started from its last force over `dt`; None when it is not a
/// contact or its point has left its seat.
fn contact<const D: usize>(
    body: &RigidBody<D>,
    (k, support): (usize, &Support<D>),
    settings: &SolverSettings,
    dt: f64,
) -> Option<Block<D>> {
    let SupportKind::Contact {
        point,
        plane,
        mu,
        seat,
    } = &support.kind
    else {
        return None;
    };
    let x = body.world_point(point);
    if seat.is_some_and(|seat| !seat.holds(plane, &x)) {
        return None;
    }
    Some(point_contact(
        body,
        k,
        point,
        plane,
        *mu,
        support.force * dt,
        settings,
        dt,
    ))
}

/// The rows of the step's touch points of touch support `k`, from zero impulse (the points
/// move over the body from step to step, so a point's last impulse is no guess for another).
fn touches<const D: usize>(
    body: &RigidBody<D>,
    (k, support): (usize, &Support<D>),
    touches: &[Touch<D>],
    settings: &SolverSettings,
    dt: f64,
) -> Vec<Block<D>> {
    let SupportKind::Touch { mu } = support.kind else {
        return Vec::new();
    };
    touches
        .iter()
        .filter(|t| t.support == k)
        .map(|t| {
            let none = Vector::zeros();
            point_contact(body, k, &t.point, &t.plane, mu, none, settings, dt)
        })
        .collect()
}

/// The normal and friction rows of the body-frame `point` against `plane` for support `k`,
/// warm-started from the impulse `last`.
#[allow(clippy::too_many_arguments)]
fn point_contact<const D: usize>(
    body: &RigidBody<D>,
    k: usize,
    point: &Vector<D>,
    plane: &Plane<D>,
    mu: f64,
    last: Vector<D>,
    settings: &SolverSettings,
    dt: f64,
) -> Block<D> {
    let r = body.offset(point);
    let x = body.position + r;
    let gap = plane.gap(&x);
    let removed = settings.correction(gap, if gap > 0.0 { 1.0 } else { settings.baumgarte });
    let mut normal = Row::new(body, k, r, plane.normal);
    normal.target = -removed / dt;
    normal.lambda = last.dot(&plane.normal).max(0.0);
    let mut tangents: Vec<Row<D>> = tangents(&plane.normal)
        .into_iter()
        .map(|t| Row::new(body, k, r, t))
        .collect();
    // One effective mass for all tangent rows: the projection onto the disk then keeps the
    // friction impulse opposite to the slip at the fixed point (λ ∝ −m v). With each row's own
    // mass it would lean towards the stiffer direction (λ ∝ −diag(m) v) and a sliding box
    // would veer off its push. The smallest mass under-relaxes the stiffer row: safe.
    let common = tangents
        .iter()
        .map(|t| t.mass)
        .fold(f64::INFINITY, f64::min);
    let start: Vec<f64> = tangents
        .iter_mut()
        .map(|t| {
            t.mass = common;
            last.dot(&t.dir)
        })
        .collect();
    let scale = cone_scale(&start, mu * normal.lambda);
    for (t, l) in tangents.iter_mut().zip(start) {
        t.lambda = l * scale;
    }
    Block::Contact {
        normal,
        tangents,
        mu,
    }
}

/// The rows of every intact anchor in one block, from zero impulse; None without anchors.
fn anchors<const D: usize>(
    body: &RigidBody<D>,
    supports: &[(usize, &Support<D>)],
    settings: &SolverSettings,
    dt: f64,
) -> Option<Block<D>> {
    let mut rows = Vec::new();
    for &(k, s) in supports {
        if let SupportKind::Anchor { point, at, .. } = &s.kind {
            let r = body.offset(point);
            let drift = body.position + r - at;
            for axis in 0..D {
                let mut row = Row::new(body, k, r, unit(axis));
                row.target = -settings.correction(drift[axis], settings.baumgarte) / dt;
                rows.push(row);
            }
        }
    }
    if rows.is_empty() {
        return None;
    }
    let n = rows.len();
    let coupling = DMatrix::from_fn(n, n, |i, j| {
        body.coupling((&rows[i].r, &rows[i].dir), (&rows[j].r, &rows[j].dir))
    });
    // Singular values below 10⁻¹² of the largest are redundancies (two anchors holding the same
    // motion), not stiffness: their directions get no impulse.
    let inverse = coupling
        .clone()
        .pseudo_inverse(1e-12 * coupling.amax())
        .expect("the tolerance is non-negative");
    Some(Block::Anchors {
        rows,
        coupling,
        inverse,
    })
}

/// Gauss–Seidel sweeps over `blocks`, each over all normal rows and then all friction rows (so
/// that a sweep's friction bounds are those of its normal impulses), until no row changes by more than the tolerance or the
/// solve's sweeps are used up; returns the last sweep's largest change.
fn converge<const D: usize>(
    body: &mut RigidBody<D>,
    blocks: &mut [Block<D>],
    settings: &SolverSettings,
    report: &mut SolveReport,
) -> f64 {
    let mut residual = f64::INFINITY;
    while report.iterations < settings.max_iterations && residual > settings.tolerance {
        report.iterations += 1;
        let normal = blocks.iter_mut().map(|b| b.sweep_normal(body));
        let normal = normal.fold(0.0, f64::max);
        let friction = blocks.iter_mut().map(|b| b.sweep_friction(body));
        residual = friction.fold(normal, f64::max);
    }
    residual
}

/// Solves the reactions of the intact supports (a touch support at its `touch_points` of the
/// step) for the body's current (kicked) velocities, applies them to the body and stores each
/// support's mean force over `dt`.
pub fn solve<const D: usize>(
    body: &mut RigidBody<D>,
    supports: &mut [Support<D>],
    touch_points: &[Touch<D>],
    settings: &SolverSettings,
    dt: f64,
) -> SolveReport {
    let intact: Vec<(usize, &Support<D>)> = supports
        .iter()
        .enumerate()
        .filter(|(_, s)| !s.broken)
        .collect();
    let mut contacts: Vec<Block<D>> = intact
        .iter()
        .filter_map(|&s| contact(body, s, settings, dt))
        .collect();
    for &s in &intact {
        contacts.extend(touches(body, s, touch_points, settings, dt));
    }
    let mut anchors = anchors(body, &intact, settings, dt);
    for row in contacts.iter().flat_map(Block::rows) {
        body.apply_impulse(&row.r, &row.impulse());
    }
    let mut report = SolveReport {
        iterations: 0,
        residual: 0.0,
        converged: false,
    };
    let mut inner = converge(body, &mut contacts, settings, &mut report);
    let mut outer: f64 = 0.0;
    if let Some(anchors) = &mut anchors {
        while report.iterations < settings.max_iterations {
            report.iterations += 1;
            outer = anchors.sweep_normal(body);
            if outer <= settings.tolerance {
                break;
            }
            inner = converge(body, &mut contacts, settings, &mut report);
        }
    }
    report.residual = inner.max(outer);
    report.converged = report.residual <= settings.tolerance;
    for s in supports.iter_mut() {
        s.force = Vector::zeros();
    }
    for row in contacts.iter().chain(&anchors).flat_map(Block::rows) {
        supports[row.support].force += row.impulse() / dt;
    }
    report
}
