//! The validated, typed configuration the solver consumes. Built only by `config::load*`
//! from the raw YAML structs after every check has passed; vectors have exactly `dimension`
//! components (2D: x, z).

use crate::kernel::KernelKind;
use serde::Deserialize;
use std::path::PathBuf;

/// A pipeline file (`pipeline.yaml`): which case and which stages.
#[derive(Debug, Clone, PartialEq)]
pub struct Pipeline {
    pub path: PathBuf,
    /// The case file, resolved relative to the pipeline file's folder.
    pub case: PathBuf,
    /// Stages in order; for now only `Simulate`.
    pub stages: Vec<StageName>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StageName {
    Voxelize,
    Simulate,
    Post,
    Report,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// The file it came from (for messages and run manifests).
    pub path: PathBuf,
    pub name: String,
    pub description: String,
    pub dimension: usize,
    pub fluid: Fluid,
    pub walls: Vec<Solid>,
    /// One name per wall (`walls[i].name`, default `wall<i>`), unique: the column prefix in forces.csv.
    pub wall_names: Vec<String>,
    /// Per wall: the rigid body it is (`walls[i].body`), None for a fixed solid.
    pub bodies: Vec<Option<Body>>,
    pub domain: Domain,
    pub resolution: Resolution,
    pub simulate: Simulate,
    pub output: Output,
    /// The post and report stages' settings; `None` without a `post:` section.
    pub post: Option<Post>,
    /// The inflow buffer (`inflow:`); `None`: no water enters.
    pub inflow: Option<Inflow>,
    /// The outflow plane (`outflow:`); `None`: no water leaves.
    pub outflow: Option<Outflow>,
}

/// The inflow buffer (scenario::inflow): the box [min, max] (its lower z the bed), in which the
/// water up to `depth` above the bed moves at `velocity` along +x and new layers are made.
#[derive(Debug, Clone, PartialEq)]
pub struct Inflow {
    pub min: Vec<f64>,
    pub max: Vec<f64>,
    /// h_in [m], at most the box's height.
    pub depth: f64,
    /// U [m/s] along +x, > 0.
    pub velocity: f64,
}

/// The outflow plane (scenario::outflow): fluid particles with x > `x` are deleted.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outflow {
    pub x: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Fluid {
    /// ρ₀ [kg/m³].
    pub density: f64,
    /// ν [m²/s].
    pub viscosity: f64,
    /// |g| [m/s²], acting along −z.
    pub gravity: f64,
    /// Extra uniform body acceleration [m/s²] (drives channel flows), length = dimension.
    pub body_force: Vec<f64>,
    pub regions: Vec<Region>,
}

/// Water with an initial velocity: an axis-aligned box, or the inside of a closed mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct Region {
    /// The box, or the mesh's bounding box (2D: of its section).
    pub min: Vec<f64>,
    pub max: Vec<f64>,
    pub velocity: Vec<f64>,
    /// Fill around the solids inside the region instead of rejecting a region that overlaps them.
    pub carve: bool,
    /// The closed mesh whose inside (signed distance < 0) is the water; None for a box.
    pub mesh: Option<MeshGeometry>,
}

/// How the fluid moves a body (issue 6; DESIGN §2, coupling).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BodyCoupling {
    /// A Newton–Euler body driven by the fluid's force on its shell of wall particles.
    #[default]
    Force,
    /// The paper's passively moving solid (§5.1, Koshizuka): the solid filled with particles
    /// solved as fluid of its density, then made rigid (eqs. 17–19).
    Pms,
}

/// A box or mesh moved by the fluid as a rigid body (issue 6).
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    pub coupling: BodyCoupling,
    /// kg/m³; the mass and inertia follow from the solid's volume (2D: its section, per metre).
    pub density: f64,
    /// Initial velocity of the centre of mass [m/s].
    pub velocity: Vec<f64>,
    /// Initial angular velocity (ω_x, ω_y, ω_z) [rad/s]; a 2D body turns about y only.
    pub angular_velocity: [f64; 3],
    pub supports: Vec<BodySupport>,
}

/// A support of a body; points are world points at the start, on (or in) the body.
#[derive(Debug, Clone, PartialEq)]
pub struct BodySupport {
    /// Its name in bodies.csv (default `s<k>`).
    pub name: String,
    pub kind: BodySupportKind,
}

#[derive(Debug, Clone, PartialEq)]
pub enum BodySupportKind {
    /// The point rests on a horizontal plane at its own height, friction μ; bounded to a seat
    /// of the given half length about the point when given.
    Bearing {
        at: Vec<f64>,
        mu: f64,
        seat_half_length: Option<f64>,
    },
    /// The point against the vertical plane x = at[0], pushing along `facing` (±1).
    Stopper { at: Vec<f64>, facing: f64, mu: f64 },
    /// The point held where it is up to `capacity` [N; N/m in 2D], then broken.
    Anchor { at: Vec<f64>, capacity: f64 },
    /// Every vertex of the body's outline against the floor z = height, friction μ.
    Ground { height: f64, mu: f64 },
    /// Contact with the fixed walls `with` (indices into the case's walls: boxes and meshes)
    /// wherever the body meets them, friction μ (coupling::collide).
    Contact { with: Vec<usize>, mu: f64 },
}

#[derive(Debug, Clone, PartialEq)]
pub enum Solid {
    /// The solid around an axis-aligned interior box; `open_top` removes the lid.
    Tank {
        min: Vec<f64>,
        max: Vec<f64>,
        open_top: bool,
    },
    /// A solid axis-aligned box.
    Box { min: Vec<f64>, max: Vec<f64> },
    /// The half-space behind a plane; `normal` (unit after validation) points into the fluid.
    Plane { point: Vec<f64>, normal: Vec<f64> },
    /// A closed triangle mesh, loaded and checked during validation.
    Mesh(MeshWall),
}

/// A mesh file: where it came from, how it is placed, and the checked geometry (a mesh wall
/// or a mesh fluid region).
#[derive(Debug, Clone, PartialEq)]
pub struct MeshGeometry {
    /// The mesh file, resolved relative to the case file's folder.
    pub file: PathBuf,
    pub placement: crate::geometry::Placement,
    pub solid: std::sync::Arc<crate::geometry::MeshSolid>,
    /// The cross-section at y = `slice_y` (2D cases only).
    pub section: Option<std::sync::Arc<crate::geometry::Section>>,
}

impl MeshGeometry {
    /// The bounding box in the case's components (2D: x, z of the section).
    pub fn bounds(&self, dim: usize) -> (Vec<f64>, Vec<f64>) {
        match &self.section {
            Some(section) if dim == 2 => {
                let (lo, hi) = section.bounds();
                (lo.to_vec(), hi.to_vec())
            }
            _ => (self.solid.lo.to_vec(), self.solid.hi.to_vec()),
        }
    }
}

/// A mesh solid: the geometry and what the wall does with it.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshWall {
    pub geometry: MeshGeometry,
    /// Fill the solid with wall particles (PMS bodies) instead of a shell one support thick.
    pub fill: bool,
    /// The solid's density [kg/m³] for its mass properties (default 2500, reinforced concrete).
    pub density: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Domain {
    /// Periodic axes (0 = x, 1 = y in 3D); never the vertical axis.
    pub periodic: Vec<usize>,
    /// Bounds of the computational domain; a fluid particle outside them is a blow-up.
    /// Periodic axes wrap at these bounds.
    pub min: Vec<f64>,
    pub max: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Resolution {
    /// Particle spacing d₀ [m].
    pub d0: f64,
    /// Smoothing length ratio h/d₀.
    pub h_over_d0: f64,
    pub kernel: KernelKind,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BoundaryKind {
    /// The paper's virtual markers (§3).
    VirtualMarker,
    /// Fixed dummy particles with Adami et al. (2012) pressure extrapolation.
    Dummy,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Relaxation {
    /// α fixed per step.
    Alpha(f64),
    /// α = min(1, Δt/τ) with τ in seconds (DESIGN §2).
    Tau(f64),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Turbulence {
    None,
    /// Smagorinsky sub-particle-scale eddy viscosity (the paper's τ term).
    Sps,
}

/// What sets the no-slip part of a wall's shear (isph::wall_law).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WallModel {
    /// The velocity jump of the β-mirrored wall (eq. 12) with the fluid's own viscosity.
    None,
    /// The smooth-wall log law (a turbulent wall; needs `turbulence: sps`).
    LogLaw,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FreeSurfaceRule {
    /// ∇·r below a threshold, wall particles counted (default).
    Divergence,
    /// ρ*/ρ₀ below a threshold (the paper's set-up).
    Density,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeSurface {
    pub rule: FreeSurfaceRule,
    pub threshold: f64,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shifting {
    /// Lind et al. (2012) coefficient A in δr = −A h ‖u‖ Δt ∇C (0 disables).
    pub coefficient: f64,
    /// Cap on |δr| as a fraction of d₀.
    pub max_fraction: f64,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solver {
    pub tolerance: f64,
    pub max_iterations: usize,
    /// `ilu0` (default) or `jacobi`.
    pub preconditioner: crate::linalg::PreconditionerKind,
    /// Parallel parts of the ILU(0) factor (`linalg::ilu`).
    pub ilu_parts: usize,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeStep {
    pub cfl: f64,
    pub viscous: f64,
    pub force: f64,
    /// Upper bound on Δt [s].
    pub max: f64,
    /// A fixed Δt [s]; still checked against the limits each step.
    pub fixed: Option<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BlowUp {
    /// Largest allowed compression ρ*/ρ_ref − 1 before the run stops (default 0.5: an impact
    /// compresses single particles by ~20 % for a step at coarse resolution and recovers).
    pub max_density_error: f64,
    /// Largest allowed particle speed [m/s].
    pub max_speed: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Simulate {
    pub end_time: f64,
    pub boundary: BoundaryKind,
    pub beta: f64,
    pub relaxation: Relaxation,
    /// θ of the position update r^{n+1} = rⁿ + Δt [(1 + θ) u^{n+1} − θ uⁿ] (`isph::step`).
    pub position_theta: f64,
    /// Compression the density term of eq. 4 leaves alone (`isph::density::relaxed_error`).
    pub density_dead_band: f64,
    pub turbulence: Turbulence,
    pub smagorinsky: f64,
    pub wall_model: WallModel,
    pub free_surface: FreeSurface,
    pub shifting: Option<Shifting>,
    pub solver: Solver,
    pub time_step: TimeStep,
    pub blow_up: BlowUp,
    pub checkpoint: Checkpoint,
}

/// When `simulate` writes a checkpoint (either rule, whichever comes first; neither: only on
/// an interruption by SIGINT/SIGTERM).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Checkpoint {
    /// Simulated seconds between checkpoints.
    pub every_time: Option<f64>,
    /// Wall-clock minutes between checkpoints.
    pub every_wall_minutes: Option<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GaugeKind {
    Pressure,
    Velocity,
    /// Water level: the top of the water column standing on the point, from the fluid within
    /// one d₀ of it horizontally (`water_level::column_top`); the point belongs on the bed.
    Level,
    /// A pressure sensor on a wall: the face pressure at the point (on the wall's surface)
    /// from the wall particles that bear the water, as in the surface integral of forces.
    WallPressure,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Gauge {
    pub name: String,
    pub kind: GaugeKind,
    pub at: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Output {
    /// Simulated seconds between frames (0: no frames but the first and last).
    pub frame_interval: f64,
    /// Simulated seconds between the rows of gauges.csv and forces.csv (0: every step).
    pub probe_interval: f64,
    pub gauges: Vec<Gauge>,
}

/// The post stage's filter, the body it judges and the report's comparisons (`post:`).
#[derive(Debug, Clone, PartialEq)]
pub struct Post {
    /// Butterworth design cutoff per pass [Hz] (`post::Cutoff::PerPass`: −6 dB after
    /// forward–backward filtering; ARCHITECTURE.md, "Force filtering").
    pub cutoff_hz: f64,
    /// Butterworth order (default 4).
    pub order: usize,
    /// The girder: the body the design comparison and verdict are for (default: every body).
    pub body: Option<String>,
    pub design: Option<Design>,
    /// Supports and weight for the wash-out verdict.
    pub supports: Option<crate::post::Supports>,
}

/// The girder's dimensions and the flow speed for the design-code formulas.
#[derive(Debug, Clone, PartialEq)]
pub struct Design {
    /// B: width along the flow [m].
    pub width: f64,
    /// D: depth [m].
    pub depth: f64,
    /// Span the force acts on [m]; 1 in 2D (forces per metre).
    pub span: f64,
    pub speed: DesignSpeed,
}

/// The flow speed U of the drag formulas.
#[derive(Debug, Clone, PartialEq)]
pub enum DesignSpeed {
    /// Given in the case [m/s].
    Value(f64),
    /// The peak horizontal velocity of this velocity gauge.
    Gauge(String),
}
