//! The file schema as serde structs, close to the YAML. Numbers are [`Num`] so that a wrong
//! type is reported by the validator together with the expected range and unit.

use super::model::{
    BodyCoupling, BoundaryKind, FreeSurfaceRule, GaugeKind, StageName, Turbulence, WallModel,
};
use crate::kernel::KernelKind;
use serde::de::{self, Deserializer, Visitor};
use serde::Deserialize;
use std::fmt;

/// A value where a number is expected, kept as written when it is not one.
#[derive(Debug, Clone, PartialEq)]
pub enum Num {
    Value(f64),
    /// A string, such as `high` or `2 cm`.
    Text(String),
    /// Something else, already described for messages (`true`, `a list`).
    Other(String),
}

impl<'de> Deserialize<'de> for Num {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_any(NumVisitor)
    }
}

struct NumVisitor;

impl<'de> Visitor<'de> for NumVisitor {
    type Value = Num;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a number")
    }
    fn visit_f64<E>(self, v: f64) -> Result<Num, E> {
        Ok(Num::Value(v))
    }
    fn visit_i64<E>(self, v: i64) -> Result<Num, E> {
        Ok(Num::Value(v as f64))
    }
    fn visit_u64<E>(self, v: u64) -> Result<Num, E> {
        Ok(Num::Value(v as f64))
    }
    fn visit_str<E>(self, v: &str) -> Result<Num, E> {
        Ok(Num::Text(v.to_owned()))
    }
    fn visit_bool<E>(self, v: bool) -> Result<Num, E> {
        Ok(Num::Other(v.to_string()))
    }
    fn visit_unit<E>(self) -> Result<Num, E> {
        Ok(Num::Other("nothing (null)".into()))
    }
    fn visit_seq<A: de::SeqAccess<'de>>(self, _seq: A) -> Result<Num, A::Error> {
        Ok(Num::Other("a list".into()))
    }
    fn visit_map<A: de::MapAccess<'de>>(self, _map: A) -> Result<Num, A::Error> {
        Ok(Num::Other("a mapping".into()))
    }
}

pub type Vector = Vec<Num>;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Case {
    pub version: Num,
    pub case: String,
    pub description: Option<String>,
    pub dimension: Num,
    pub fluid: Fluid,
    #[serde(default)]
    pub walls: Vec<Wall>,
    pub domain: Option<Domain>,
    pub resolution: Resolution,
    pub simulate: Simulate,
    pub output: Option<Output>,
    pub post: Option<Post>,
    pub inflow: Option<Inflow>,
    pub outflow: Option<Outflow>,
}

/// The inflow buffer (`inflow:`): a box whose water moves at `velocity` along +x, `depth` deep
/// above the box's lower z.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Inflow {
    pub min: Vector,
    pub max: Vector,
    pub depth: Num,
    pub velocity: Num,
}

/// The outflow plane (`outflow:`): fluid particles beyond `x` are deleted.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Outflow {
    pub x: Num,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fluid {
    pub density: Option<Num>,
    pub viscosity: Option<Num>,
    pub gravity: Option<Num>,
    pub body_force: Option<Vector>,
    pub regions: Vec<Region>,
}

/// One fluid region: `min` and `max` (a box) or `mesh` (checked by the validator).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Region {
    pub min: Option<Vector>,
    pub max: Option<Vector>,
    pub mesh: Option<Mesh>,
    pub velocity: Option<Vector>,
    pub carve: Option<bool>,
}

/// One wall item: exactly one of the four must be given (checked by the validator).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Wall {
    /// The body's name in forces.csv (default `wall<i>`).
    pub name: Option<String>,
    pub tank: Option<Tank>,
    pub r#box: Option<SolidBox>,
    pub plane: Option<Plane>,
    pub mesh: Option<Mesh>,
    /// Makes a box or mesh a rigid body moved by the fluid (issue 6).
    pub body: Option<Body>,
}

/// A rigid body: its density, initial velocity and supports.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Body {
    pub coupling: Option<BodyCoupling>,
    pub density: Option<Num>,
    pub velocity: Option<Vector>,
    pub angular_velocity: Option<Vector>,
    #[serde(default)]
    pub supports: Vec<BodySupport>,
}

/// One support item: exactly one of the five (checked by the validator).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodySupport {
    pub name: Option<String>,
    pub bearing: Option<Bearing>,
    pub stopper: Option<Stopper>,
    pub anchor: Option<Anchor>,
    pub ground: Option<Ground>,
    pub contact: Option<Contact>,
}

/// Contact with fixed walls of the case (`contact: { with: [pier, bed], mu: 0.6 }`).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Contact {
    pub with: Vec<String>,
    pub mu: Num,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Bearing {
    pub at: Vector,
    pub mu: Num,
    pub seat_half_length: Option<Num>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stopper {
    pub at: Vector,
    pub facing: Num,
    pub mu: Option<Num>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Anchor {
    pub at: Vector,
    pub capacity: Num,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Ground {
    pub height: Num,
    pub mu: Num,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Mesh {
    pub file: String,
    pub units: Option<String>,
    pub scale: Option<Num>,
    pub rotate_deg: Option<Vector>,
    pub translate: Option<Vector>,
    pub slice_y: Option<Num>,
    pub fill: Option<bool>,
    pub density: Option<Num>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tank {
    pub min: Vector,
    pub max: Vector,
    pub open_top: Option<bool>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolidBox {
    pub min: Vector,
    pub max: Vector,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Plane {
    pub point: Vector,
    pub normal: Vector,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Domain {
    #[serde(default)]
    pub periodic: Vec<String>,
    pub min: Option<Vector>,
    pub max: Option<Vector>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Resolution {
    pub d0: Num,
    pub h_over_d0: Option<Num>,
    pub kernel: Option<KernelKind>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Simulate {
    pub end_time: Num,
    pub boundary: Option<BoundaryKind>,
    pub beta: Option<Num>,
    pub alpha: Option<Num>,
    pub alpha_tau: Option<Num>,
    pub position_theta: Option<Num>,
    pub density_dead_band: Option<Num>,
    pub turbulence: Option<Turbulence>,
    pub smagorinsky: Option<Num>,
    pub wall_model: Option<WallModel>,
    #[serde(default)]
    pub free_surface: FreeSurface,
    pub shifting: Option<Shifting>,
    #[serde(default)]
    pub solver: Solver,
    #[serde(default)]
    pub time_step: TimeStep,
    #[serde(default)]
    pub blow_up: BlowUp,
    pub checkpoint: Option<Checkpoint>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Checkpoint {
    pub every_time: Option<Num>,
    pub every_wall_minutes: Option<Num>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FreeSurface {
    pub rule: Option<FreeSurfaceRule>,
    pub threshold: Option<Num>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Shifting {
    pub coefficient: Option<Num>,
    pub max_fraction: Option<Num>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Solver {
    pub tolerance: Option<Num>,
    pub max_iterations: Option<Num>,
    pub preconditioner: Option<crate::linalg::PreconditionerKind>,
    pub ilu_parts: Option<Num>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimeStep {
    pub cfl: Option<Num>,
    pub viscous: Option<Num>,
    pub force: Option<Num>,
    pub max: Option<Num>,
    pub fixed: Option<Num>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BlowUp {
    pub max_density_error: Option<Num>,
    pub max_speed: Option<Num>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Output {
    pub frame_interval: Option<Num>,
    pub probe_interval: Option<Num>,
    #[serde(default)]
    pub gauges: Vec<Gauge>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Gauge {
    pub name: String,
    pub kind: GaugeKind,
    pub at: Vector,
}

/// The post and report stages' settings (`post:`).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Post {
    pub cutoff_hz: Num,
    pub order: Option<Num>,
    pub body: Option<String>,
    pub design: Option<Design>,
    pub supports: Option<Supports>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Design {
    pub width: Num,
    pub depth: Num,
    pub span: Option<Num>,
    pub velocity: Option<Num>,
    pub velocity_gauge: Option<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Supports {
    pub friction: Num,
    pub anchor_capacity: Option<Num>,
    pub weight: Option<Num>,
    pub density: Option<Num>,
    pub area: Option<Num>,
    pub weight_arm: Num,
    pub centre_arm: Option<Num>,
    pub centre_height: Num,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pipeline {
    pub version: Num,
    pub case: String,
    pub stages: Option<Vec<StageName>>,
}
