//! Bit-exact encoding of a [`RigidSystem`] for checkpoints, in the manner of
//! `io::state_codec`: every struct is taken apart by an exhaustive pattern (no `..`), so a
//! field added to a body, a support or the solver settings does not compile until it is saved
//! and restored. The support geometry is encoded with its state (the broken flags and the
//! last forces, which warm-start the next solve and so must be restored for a bitwise resume).

use super::body::RigidBody;
use super::inertia::Inertia;
use super::solver::SolverSettings;
use super::supports::{Plane, Seat, Support, SupportKind};
use super::system::RigidSystem;
use crate::io::binary::{Reader, Writer};
use crate::io::state_codec::{read_vector, vector};
use nalgebra::{Quaternion, UnitQuaternion, Vector4};

type Read<T> = Result<T, String>;

const CONTACT: u8 = 0;
const ANCHOR: u8 = 1;
const TOUCH: u8 = 2;

fn quaternion(w: &mut Writer, q: &UnitQuaternion<f64>) {
    vector(w, &q.quaternion().coords);
}

fn read_quaternion(r: &mut Reader, what: &str) -> Read<UnitQuaternion<f64>> {
    let c: Vector4<f64> = read_vector(r, what)?;
    let norm = c.norm();
    if norm.is_nan() || (norm - 1.0).abs() > 1e-9 {
        return Err(format!("{what} is not a unit quaternion (norm {norm})"));
    }
    Ok(UnitQuaternion::new_unchecked(Quaternion::from(c)))
}

fn encode_body<const D: usize>(w: &mut Writer, b: &RigidBody<D>) {
    let RigidBody {
        mass,
        inertia: Inertia { moments, axes },
        position,
        orientation,
        velocity,
        angular_momentum,
    } = b;
    w.f64(*mass);
    vector(w, moments);
    quaternion(w, axes);
    vector(w, position);
    quaternion(w, orientation);
    vector(w, velocity);
    vector(w, angular_momentum);
}

fn positive(x: f64, what: &str) -> Read<f64> {
    if x > 0.0 && x.is_finite() {
        Ok(x)
    } else {
        Err(format!("{what} must be positive, got {x}"))
    }
}

fn decode_body<const D: usize>(r: &mut Reader) -> Read<RigidBody<D>> {
    let mass = positive(r.f64("body mass")?, "body mass")?;
    let moments: nalgebra::Vector3<f64> = read_vector(r, "principal moments")?;
    for i in moments.iter() {
        positive(*i, "principal moment")?;
    }
    Ok(RigidBody {
        mass,
        inertia: Inertia {
            moments,
            axes: read_quaternion(r, "principal axes")?,
        },
        position: read_vector(r, "body position")?,
        orientation: read_quaternion(r, "body orientation")?,
        velocity: read_vector(r, "body velocity")?,
        angular_momentum: read_vector(r, "angular momentum")?,
    })
}

fn encode_support<const D: usize>(w: &mut Writer, s: &Support<D>) {
    let Support {
        name,
        kind,
        force,
        broken,
    } = s;
    w.str(name);
    match kind {
        SupportKind::Contact {
            point,
            plane: Plane { normal, offset },
            mu,
            seat,
        } => {
            w.u8(CONTACT);
            vector(w, point);
            vector(w, normal);
            w.f64(*offset);
            w.f64(*mu);
            w.bool(seat.is_some());
            if let Some(Seat {
                centre,
                half_length,
            }) = seat
            {
                vector(w, centre);
                w.f64(*half_length);
            }
        }
        SupportKind::Anchor {
            point,
            at,
            capacity,
        } => {
            w.u8(ANCHOR);
            vector(w, point);
            vector(w, at);
            w.f64(*capacity);
        }
        SupportKind::Touch { mu } => {
            w.u8(TOUCH);
            w.f64(*mu);
        }
    }
    vector(w, force);
    w.bool(*broken);
}

fn decode_support<const D: usize>(r: &mut Reader) -> Read<Support<D>> {
    let name = r.str("support name")?;
    let kind = match r.u8("support kind")? {
        CONTACT => SupportKind::Contact {
            point: read_vector(r, "contact point")?,
            plane: Plane {
                normal: read_vector(r, "plane normal")?,
                offset: r.f64("plane offset")?,
            },
            mu: r.f64("friction coefficient")?,
            seat: match r.bool("seat flag")? {
                true => Some(Seat {
                    centre: read_vector(r, "seat centre")?,
                    half_length: r.f64("seat half-length")?,
                }),
                false => None,
            },
        },
        ANCHOR => SupportKind::Anchor {
            point: read_vector(r, "anchor point")?,
            at: read_vector(r, "anchor position")?,
            capacity: r.f64("anchor capacity")?,
        },
        TOUCH => SupportKind::Touch {
            mu: r.f64("friction coefficient")?,
        },
        k => return Err(format!("unknown support kind {k} of support {name:?}")),
    };
    Ok(Support {
        name,
        kind,
        force: read_vector(r, "support force")?,
        broken: r.bool("broken flag")?,
    })
}

pub fn encode_rigid<const D: usize>(w: &mut Writer, s: &RigidSystem<D>) {
    let RigidSystem {
        body,
        supports,
        settings:
            SolverSettings {
                max_iterations,
                tolerance,
                baumgarte,
                slop,
            },
        acceleration,
        angular_acceleration,
        touches: _,
    } = s;
    encode_body(w, body);
    w.seq(supports, encode_support);
    w.u32(*max_iterations);
    w.f64(*tolerance);
    w.f64(*baumgarte);
    w.f64(*slop);
    vector(w, acceleration);
    vector(w, angular_acceleration);
}

pub fn decode_rigid<const D: usize>(r: &mut Reader) -> Read<RigidSystem<D>> {
    Ok(RigidSystem {
        body: decode_body(r)?,
        // A support takes at least its name's length, kind, one number (a touch's μ), force
        // and flag.
        supports: r.seq(8 + 1 + 8 + 8 * D + 1, "supports", decode_support)?,
        settings: SolverSettings {
            max_iterations: r.u32("solver iterations")?,
            tolerance: r.f64("solver tolerance")?,
            baumgarte: r.f64("Baumgarte factor")?,
            slop: r.f64("contact slop")?,
        },
        acceleration: read_vector(r, "body acceleration")?,
        angular_acceleration: read_vector(r, "body angular acceleration")?,
        touches: Vec::new(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::binary::testing::{every_truncation_fails, round_trip};
    use crate::rigid::{Support, Wrench};
    use crate::Vector;
    use nalgebra::{Matrix3, Vector3};

    /// A 3D system with every support kind, moved and loaded so that no field is at its
    /// default: forces, a broken anchor, a turned orientation, non-zero momenta.
    fn sample() -> RigidSystem<3> {
        let t = Matrix3::new(4.0, 0.5, -0.3, 0.5, 3.0, 0.2, -0.3, 0.2, 2.0);
        let body = RigidBody::new(
            7.0,
            Inertia::from_tensor(&t),
            Vector::<3>::new(0.1, 0.2, 1.0),
        );
        let under = Vector::<3>::new(0.4, 0.3, -1.0);
        let supports = vec![
            Support::bearing("bearing", under, 0.0, 0.6).with_seat(Vector::<3>::zeros(), 2.0),
            Support::stopper("stopper", Vector::<3>::new(0.5, 0.0, -0.9), 0.6, -1.0, 0.1),
            Support::anchor(
                "anchor",
                under,
                under + Vector::<3>::new(0.1, 0.2, 1.0),
                5.0,
            ),
            Support::anchor("weak", -under, -under, 1e-3),
            Support::touch("pier", 0.4),
        ];
        let mut s = RigidSystem::new(body, supports);
        s.body.set_angular_velocity(&Vector3::new(0.3, -1.0, 0.7));
        let push = Wrench::at(
            &Vector::<3>::new(0.0, 0.1, 0.4),
            Vector::<3>::new(30.0, 1.0, 5.0),
        );
        for _ in 0..3 {
            s.step(&push, &Vector::<3>::new(0.0, 0.0, -9.81), 1e-3);
        }
        s
    }

    #[test]
    fn rigid_round_trip_is_bitwise() {
        let s = sample();
        assert!(s.supports.iter().any(|s| s.broken));
        assert!(s.supports.iter().any(|s| s.force != Vector::<3>::zeros()));
        let (_, back) = round_trip(&s, encode_rigid, decode_rigid::<3>);
        // The restored system continues exactly as the original.
        let (mut a, mut b) = (s, back);
        let g = Vector::<3>::new(0.0, 0.0, -9.81);
        a.step(&Wrench::zero(), &g, 1e-3);
        b.step(&Wrench::zero(), &g, 1e-3);
        assert_eq!(format!("{a:?}"), format!("{b:?}"));
    }

    #[test]
    fn every_truncation_and_a_bad_kind_are_errors() {
        let (bytes, _) = round_trip(&sample(), encode_rigid, decode_rigid::<3>);
        every_truncation_fails(&bytes, decode_rigid::<3>);
        // The first support's kind byte follows the body (1 + 3 + 4 + 3 + 4 + 3 + 3 words),
        // the support count and the name "bearing".
        let at = 8 * 21 + 8 + 8 + 7;
        let mut bad = bytes.clone();
        bad[at] = 9;
        let err = decode_rigid::<3>(&mut Reader::new(&bad)).unwrap_err();
        assert!(err.contains("unknown support kind 9"), "{err}");
    }
}
