//! A running simulation: parameters, state and the operations the driver, the tests and the
//! benchmarks share (step, forces on walls, gauges).

use crate::config::model::{Case, Gauge, GaugeKind};
use crate::coupling::{Coupling, Relaxation};
use crate::forces::{BodyForce, SurfaceIntegral};
use crate::geometry::Solids;
use crate::isph::{self, BlowUpError, Neighborhood, Params, State, StepReport, WallForce};
use crate::neighbors;
use crate::particles::{FluidSet, WallSet};
use crate::scenario::{self, SetupError, SetupReport};
use crate::Vector;

/// Fluid particles are re-sorted by cell this often, for memory locality.
const REORDER_EVERY: u64 = 25;

pub struct Simulation<const D: usize> {
    pub par: Params<D>,
    pub state: State<D>,
    pub setup: SetupReport,
    /// The case's solids (for surface integrals).
    pub solids: Solids<D>,
    /// Per solid: the point moments are taken about (forces::centre).
    pub centres: Vec<Vector<D>>,
    /// Built at the first force evaluation, not at the start: for a meshed solid it holds
    /// every surface sample's wall neighbours (3.3 GB for girder_real_voxelize_3d), which
    /// `check` never needs. The fixed solids' walls it reads do not change after the start.
    surface: std::sync::OnceLock<SurfaceIntegral<D>>,
    /// The moving bodies' wall geometry in their body frames (their states: `state.bodies`).
    pub coupling: Coupling<D>,
    /// The fluid's force on each moving body over the last step (moments about its centre
    /// of mass), in the order of `state.bodies`.
    pub loads: Vec<crate::isph::WallForce<D>>,
}

impl<const D: usize> Simulation<D> {
    /// Build the particles of `case` and start.
    pub fn new(case: &Case) -> Result<Self, SetupError> {
        let par = Params::<D>::from_case(case);
        let (fluid, walls, setup) = scenario::build::<D>(case, par.radius)?;
        Self::start(case, par, fluid, walls, setup)
    }

    /// Start from particle sets built before (the voxelize stage's particle file).
    pub fn from_sets(
        case: &Case,
        fluid: FluidSet<D>,
        walls: WallSet<D>,
    ) -> Result<Self, SetupError> {
        let setup = SetupReport {
            fluid: fluid.len(),
            walls: walls.len(),
            // Not recorded in the particle file; the voxelize stage's voxelize.json has it.
            dropped: 0,
        };
        Self::start(case, Params::<D>::from_case(case), fluid, walls, setup)
    }

    fn start(
        case: &Case,
        par: Params<D>,
        mut fluid: FluidSet<D>,
        walls: WallSet<D>,
        setup: SetupReport,
    ) -> Result<Self, SetupError> {
        let mut walls = walls;
        let (coupling, bodies) =
            Coupling::new(case, &mut walls, &mut fluid).map_err(|message| SetupError {
                file: case.path.display().to_string(),
                message,
            })?;
        let order = neighbors::cell_order(&fluid.pos, par.radius);
        fluid.permute(&order);
        let u0 = fluid.max_speed();
        let nf = fluid.len();
        let nb = Neighborhood::for_fluid(&par, &fluid, &walls);
        crate::boundary::update_velocities(&par, &nb, &mut walls, &fluid.vel);
        let (rho0, _) = isph::density_and_surface(&par, &nb, &walls);
        fluid.rho = rho0;
        let flow = scenario::flow::Flow::start(&fluid.id);
        let state = State {
            fluid,
            walls,
            time: 0.0,
            step: 0,
            dt: isph::initial_dt(&par, u0),
            f_max: par.accel.norm(),
            nu_t: vec![0.0; nf],
            bodies,
            flow,
            pressure_accel: Vec::new(),
            squeezed: Vec::new(),
        };
        let solids = Solids::from_config(&case.walls, &case.bodies);
        Ok(Simulation {
            surface: std::sync::OnceLock::new(),
            centres: case.walls.iter().map(crate::forces::centre).collect(),
            loads: Vec::new(),
            coupling,
            par,
            state,
            setup,
            solids,
        })
    }

    pub fn step(&mut self) -> Result<StepReport, BlowUpError> {
        if self.state.step > 0 && self.state.step % REORDER_EVERY == 0 {
            let order = neighbors::cell_order(&self.state.fluid.pos, self.par.radius);
            self.state.fluid.permute(&order);
        }
        self.coupling
            .find_touches(&mut self.state.bodies, self.state.dt);
        let (report, mut loads) = if self.coupling.force_bodies() == 0 {
            isph::step(&self.par, &mut self.state, None)?
        } else {
            let forced = &self.state.bodies[..self.coupling.force_bodies()];
            let mut relax = Relaxation::new(&self.coupling, forced);
            let (mut report, loads) = isph::step(&self.par, &mut self.state, Some(&mut relax))?;
            report.coupling_converged = !relax.stalled;
            (report, loads)
        };
        let st = &mut self.state;
        self.coupling
            .advance(&mut st.bodies, &mut st.walls, &loads, report.dt);
        loads.extend(self.coupling.advance_pms(
            &mut st.bodies,
            &mut st.fluid,
            &st.pressure_accel,
            report.dt,
        ));
        self.loads = loads;
        scenario::flow::exchange(&self.par, &mut self.state, report.dt);
        Ok(report)
    }

    pub fn neighborhood(&self) -> Neighborhood<D> {
        Neighborhood::for_fluid(&self.par, &self.state.fluid, &self.state.walls)
    }

    /// Fluid then wall pressures, the layout of the PPE unknowns.
    pub fn pressures(&self) -> Vec<f64> {
        let s = &self.state;
        s.fluid.p.iter().chain(s.walls.p.iter()).copied().collect()
    }

    /// Forces on every solid of the case, in the order of its `walls`: the pair forces and
    /// the surface integral (forces::BodyForce), moments about each solid's centre. A moving
    /// body reports the load of its last step (moments about its centre of mass); its surface
    /// integral is not evaluated (NaN): the surface samples are placed for the solid at rest.
    pub fn body_forces(&self) -> Vec<BodyForce<D>> {
        let nb = self.neighborhood();
        let s = &self.state;
        let p = self.pressures();
        let moving: Vec<u16> = self.coupling.solids().collect();
        let (vel_visc, shear) =
            crate::boundary::viscous_velocities(&self.par, &nb, &s.walls, &s.fluid.vel);
        (0..self.centres.len())
            .map(|b| {
                let body = b as u16;
                if let Some(k) = moving.iter().position(|&m| m == body) {
                    return BodyForce {
                        pair: self.loads.get(k).copied().unwrap_or(WallForce {
                            pressure: Vector::<D>::zeros(),
                            viscous: Vector::<D>::zeros(),
                            moment: [0.0; 3],
                        }),
                        surface: Vector::<D>::repeat(f64::NAN),
                        surface_moment: [f64::NAN; 3],
                    };
                }
                let centre = &self.centres[b];
                let (pair, _) = isph::wall_forces(
                    &self.par,
                    &nb,
                    &p,
                    &s.fluid.vel,
                    &s.walls,
                    &vel_visc,
                    &s.nu_t,
                    shear.as_ref(),
                    body,
                    centre,
                );
                let (surface, surface_moment) = self
                    .surface
                    .get_or_init(|| SurfaceIntegral::new(&self.par, &self.solids, &s.walls))
                    .force(&self.par, &self.solids, &s.walls, body, centre);
                BodyForce {
                    pair,
                    surface,
                    surface_moment,
                }
            })
            .collect()
    }

    /// Values of a gauge: pressure [Pa], velocity components [m/s], or water level [m].
    /// A wall-pressure gauge with no wall particle bearing water near it reads 0 (air).
    pub fn gauge(&self, g: &Gauge) -> Vec<f64> {
        let at = Vector::<D>::from_iterator(g.at.iter().copied());
        let f = &self.state.fluid;
        let par = &self.par;
        match g.kind {
            GaugeKind::WallPressure => {
                let w = &self.state.walls;
                let near = (0..w.len()).filter(|&k| {
                    w.bears(k, par.bear_hold)
                        && par.periodic.displacement(&at, &w.pos[k]).norm() < par.radius
                });
                vec![crate::forces::face_pressure_mean(par, w, &at, near).unwrap_or(0.0)]
            }
            GaugeKind::Level => {
                let z = D - 1;
                let heights = f
                    .pos
                    .iter()
                    .filter(|x| {
                        let mut d = par.periodic.displacement(x, &at);
                        d[z] = 0.0;
                        d.norm() < par.d0
                    })
                    .map(|x| x[z])
                    .collect();
                vec![crate::water_level::column_top(at[z], heights, par.d0)]
            }
            GaugeKind::Pressure | GaugeKind::Velocity => {
                let (mut s, mut p, mut u) = (0.0, 0.0, Vector::<D>::zeros());
                for i in 0..f.len() {
                    let w = par
                        .kernel
                        .w(par.periodic.displacement(&at, &f.pos[i]).norm());
                    s += w;
                    p += w * f.p[i];
                    u += f.vel[i] * w;
                }
                let s = if s > 0.0 { s } else { 1.0 };
                match g.kind {
                    GaugeKind::Pressure => vec![p / s],
                    _ => (u / s).iter().copied().collect(),
                }
            }
        }
    }
}
