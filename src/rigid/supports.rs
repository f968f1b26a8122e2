//! Supports of a rigid body (issue 6): what holds a girder on its piers. The paper (§5.3) names
//! the missing bearings and anchors as why its girder could not rotate.
//!
//! - Bearings, side stoppers and the ground are one kind: a body-frame point in one-sided
//!   contact with a fixed plane, pushing only (compression), with Coulomb friction μ; the
//!   plane may be bounded to a seat, off which a sliding girder falls.
//! - Anchors hold a body point at a fixed world point in tension and shear while the force
//!   they carry stays within their capacity, and break for good when it does not.
//! - A touch is contact with fixed solids (piers, abutments, the bed) wherever the body meets
//!   them: its points and planes change with the pose, so the coupling finds them each step
//!   ([`Touch`], coupling::collide) and each acts as a one-sided contact with friction μ.
//!
//! Reactions are solved as impulses at the velocity level ([`super::solver`]); each support
//! keeps the mean force of its last step, which is both its report and the solver's warm start.

use crate::Vector;

/// The fixed plane {x : n·x = offset}; n is the unit normal pointing from the support towards
/// the body (the side the body's point must stay on).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plane<const D: usize> {
    pub normal: Vector<D>,
    pub offset: f64,
}

impl<const D: usize> Plane<D> {
    /// The plane through `point` with normal along `normal` (normalised here).
    pub fn new(normal: Vector<D>, point: &Vector<D>) -> Self {
        let normal = normal.normalize();
        Plane {
            offset: normal.dot(point),
            normal,
        }
    }

    /// z = height, facing up (gravity is along −z; z is the last component).
    pub fn horizontal(height: f64) -> Self {
        let mut normal = Vector::zeros();
        normal[D - 1] = 1.0;
        Plane {
            normal,
            offset: height,
        }
    }

    /// x = x₀, facing −x when `facing` < 0 (a leeward stopper against a flow along +x).
    pub fn vertical(x0: f64, facing: f64) -> Self {
        let mut normal = Vector::zeros();
        normal[0] = facing.signum();
        Plane {
            normal,
            offset: normal[0] * x0,
        }
    }

    /// Signed distance of x from the plane, positive on the body's side.
    pub fn gap(&self, x: &Vector<D>) -> f64 {
        self.normal.dot(x) - self.offset
    }
}

/// The finite part of a support plane: a bearing's seat on its pier. A contact acts only while
/// its point lies within `half_length` of `centre` along the plane (2D: an interval; 3D: a
/// disc), so a girder that slides further than its seat falls off (design codes specify this
/// as the minimum seat length).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Seat<const D: usize> {
    pub centre: Vector<D>,
    pub half_length: f64,
}

impl<const D: usize> Seat<D> {
    /// Whether the world point x (on or near `plane`) is over the seat.
    pub fn holds(&self, plane: &Plane<D>, x: &Vector<D>) -> bool {
        let d = x - self.centre;
        (d - plane.normal * plane.normal.dot(&d)).norm() <= self.half_length
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum SupportKind<const D: usize> {
    /// The body-frame `point` may not cross `plane` (over its `seat`, if bounded); friction
    /// coefficient `mu`.
    Contact {
        point: Vector<D>,
        plane: Plane<D>,
        mu: f64,
        seat: Option<Seat<D>>,
    },
    /// The body-frame `point` is held at the world point `at` while |F| ≤ `capacity`.
    Anchor {
        point: Vector<D>,
        at: Vector<D>,
        capacity: f64,
    },
    /// Contact with fixed solids at the step's [`Touch`] points, friction coefficient `mu`.
    Touch { mu: f64 },
}

/// One contact point of a [`SupportKind::Touch`] support for one step: the body-frame `point`
/// may not cross the fixed solid's tangent `plane` there (its normal pointing to the body).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Touch<const D: usize> {
    /// Index of the touch support in the system's supports.
    pub support: usize,
    pub point: Vector<D>,
    pub plane: Plane<D>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Support<const D: usize> {
    /// For reports (e.g. the columns of bodies.csv).
    pub name: String,
    pub kind: SupportKind<D>,
    /// The reaction on the body, mean over the last step, world frame (N; N/m in 2D).
    pub force: Vector<D>,
    /// An anchor whose capacity was exceeded; it never holds again. False for contacts.
    pub broken: bool,
}

impl<const D: usize> Support<D> {
    fn new(name: &str, kind: SupportKind<D>) -> Self {
        Support {
            name: name.to_string(),
            kind,
            force: Vector::zeros(),
            broken: false,
        }
    }

    /// One-sided contact of the body-frame `point` against `plane`, friction `mu`.
    pub fn contact(name: &str, point: Vector<D>, plane: Plane<D>, mu: f64) -> Self {
        assert!(mu >= 0.0, "friction coefficient must be ≥ 0");
        let seat = None;
        Self::new(
            name,
            SupportKind::Contact {
                point,
                plane,
                mu,
                seat,
            },
        )
    }

    /// Bounds a contact's plane to a seat of `half_length` about the world point `centre`.
    pub fn with_seat(mut self, centre: Vector<D>, half_length: f64) -> Self {
        if let SupportKind::Contact { seat, .. } = &mut self.kind {
            *seat = Some(Seat {
                centre,
                half_length,
            });
        }
        self
    }

    /// A bearing: the body-frame `point` on the girder's underside on a horizontal support
    /// plane at z = `height`. The ground is the same contact.
    pub fn bearing(name: &str, point: Vector<D>, height: f64, mu: f64) -> Self {
        Self::contact(name, point, Plane::horizontal(height), mu)
    }

    /// A side stopper: the body-frame `point` against the vertical plane x = `x0`, which pushes
    /// along `facing` (−1 for a leeward stopper holding a girder pushed along +x).
    pub fn stopper(name: &str, point: Vector<D>, x0: f64, facing: f64, mu: f64) -> Self {
        Self::contact(name, point, Plane::vertical(x0, facing), mu)
    }

    /// An anchor holding the body-frame `point` at the world point `at` up to `capacity` (N).
    pub fn anchor(name: &str, point: Vector<D>, at: Vector<D>, capacity: f64) -> Self {
        assert!(capacity >= 0.0, "anchor capacity must be ≥ 0");
        Self::new(
            name,
            SupportKind::Anchor {
                point,
                at,
                capacity,
            },
        )
    }

    /// The body-frame point the support acts on; none for a touch (its points vary).
    pub fn point(&self) -> Option<&Vector<D>> {
        match &self.kind {
            SupportKind::Contact { point, .. } | SupportKind::Anchor { point, .. } => Some(point),
            SupportKind::Touch { .. } => None,
        }
    }

    /// Contact with fixed solids wherever the body meets them, friction `mu`.
    pub fn touch(name: &str, mu: f64) -> Self {
        assert!(mu >= 0.0, "friction coefficient must be ≥ 0");
        Self::new(name, SupportKind::Touch { mu })
    }

    /// Whether the support carried load over the last step (a contact touching and pressing,
    /// an anchor not broken and loaded).
    pub fn loaded(&self) -> bool {
        !self.broken && self.force != Vector::<D>::zeros()
    }
}
