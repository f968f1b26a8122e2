//! A running simulation: parameters, state and the operations the driver, the tests and the
//! benchmarks share (step, forces on walls, gauges).

use crate::config::model::{Case, Gauge, GaugeKind};
use crate::geometry::{Shape, Solids};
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
}

impl<const D: usize> Simulation<D> {
    /// Build the particles of `case` and start.
    pub fn new(case: &Case) -> Result<Self, SetupError> {
        let par = Params::<D>::from_case(case);
        let (fluid, walls, setup) = scenario::build::<D>(case, par.radius)?;
        Ok(Self::start(case, par, fluid, walls, setup))
    }

    /// Start from particle sets built before (the voxelize stage's particle file).
    pub fn from_sets(case: &Case, fluid: FluidSet<D>, walls: WallSet<D>) -> Self {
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
    ) -> Self {
        let order = neighbors::cell_order(&fluid.pos, par.radius);
        fluid.permute(&order);
        let u0 = fluid.max_speed();
        let nf = fluid.len();
        let mut walls = walls;
        let nb = Neighborhood::for_fluid(&par, &fluid, &walls);
        crate::boundary::update_velocities(&par, &nb, &mut walls, &fluid.vel);
        let (rho0, _) = isph::density_and_surface(&par, &nb, &walls);
        fluid.rho = rho0;
        let state = State {
            fluid,
            walls,
            time: 0.0,
            step: 0,
            dt: isph::initial_dt(&par, u0),
            f_max: par.accel.norm(),
            nu_t: vec![0.0; nf],
        };
        Simulation {
            par,
            state,
            setup,
            solids: Solids::from_config(&case.walls),
        }
    }

    pub fn step(&mut self) -> Result<StepReport, BlowUpError> {
        if self.state.step > 0 && self.state.step % REORDER_EVERY == 0 {
            let order = neighbors::cell_order(&self.state.fluid.pos, self.par.radius);
            self.state.fluid.permute(&order);
        }
        isph::step(&self.par, &mut self.state)
    }

    pub fn neighborhood(&self) -> Neighborhood<D> {
        Neighborhood::for_fluid(&self.par, &self.state.fluid, &self.state.walls)
    }

    /// Fluid then wall pressures, the layout of the PPE unknowns.
    pub fn pressures(&self) -> Vec<f64> {
        let s = &self.state;
        s.fluid.p.iter().chain(s.walls.p.iter()).copied().collect()
    }

    /// Force of the fluid on the wall particles selected by `select(w)`.
    pub fn wall_force(&self, select: impl Fn(usize) -> bool + Sync) -> WallForce<D> {
        let nb = self.neighborhood();
        let s = &self.state;
        isph::wall_forces(
            &self.par,
            &nb,
            &self.pressures(),
            &s.fluid.vel,
            &s.walls,
            &s.nu_t,
            select,
        )
    }

    /// Pressure force of the fluid on the flat faces of the solids selected by `select(solid)`,
    /// by the surface integral of p_s = p_v − dρ₀ f·n̂ over the first layer of
    /// wall particles, each standing for an area d₀^(D−1) of every face it lies d₀/2 behind (a
    /// particle in a box's corner for both faces), and under an inclined plane every wall
    /// particle less than d₀ deep for the area d₀^(D−1) at its face point; the cross-check of
    /// DESIGN §2. Meshes need the mesh's area weights (issue 5).
    /// Virtual-marker walls only.
    pub fn surface_force(&self, select: impl Fn(u16) -> bool) -> Vector<D> {
        let w = &self.state.walls;
        let d0 = self.par.d0;
        let area = d0.powi(D as i32 - 1);
        let mut f = Vector::<D>::zeros();
        let on_face = |x: Vector<D>| {
            self.solids
                .distance(&x)
                .is_some_and(|(s, _, _)| s.abs() < 1e-9 * d0)
        };
        for k in (0..w.len()).filter(|&k| select(w.solid[k])) {
            if let Shape::Plane { .. } = self.solids.shapes[w.solid[k] as usize] {
                // Under an inclined plane the lattice points with 0 < d < d₀ are d₀^(D−1)-dense
                // per unit area: each stands for the area d₀^(D−1) at its face point x_w + d n̂.
                let face = w.pos[k] + w.normal[k] * w.dist[k];
                if w.dist[k] < d0 && on_face(face) {
                    let ps = w.p[k] + self.par.rho0 * w.dist[k] * w.f_marker[k].dot(&w.normal[k]);
                    f -= w.normal[k] * (ps * area);
                }
                continue;
            }
            for axis in 0..D {
                for sign in [-1.0, 1.0] {
                    let mut e = Vector::<D>::zeros();
                    e[axis] = sign;
                    // The face point d₀/2 away, with fluid lattice d₀/2 beyond it.
                    if on_face(w.pos[k] + e * (0.5 * d0))
                        && self
                            .solids
                            .distance(&(w.pos[k] + e * d0))
                            .is_some_and(|(s, _, _)| s > 0.0)
                    {
                        // p at the face: p_w + ρ₀ f_v·(x_face − x_w), which for the face the
                        // marker mirrors across is p_w − jump/2 = p_v − dρ₀ f_v·n̂.
                        let ps = w.p[k] + self.par.rho0 * 0.5 * d0 * w.f_marker[k].dot(&e);
                        f -= e * (ps * area);
                    }
                }
            }
        }
        f
    }

    /// Values of a gauge: pressure [Pa], velocity components [m/s], or water level [m].
    pub fn gauge(&self, g: &Gauge) -> Vec<f64> {
        let at = Vector::<D>::from_iterator(g.at.iter().copied());
        let f = &self.state.fluid;
        let par = &self.par;
        match g.kind {
            GaugeKind::Level => {
                let z = D - 1;
                let top = f
                    .pos
                    .iter()
                    .filter(|x| {
                        let mut d = par.periodic.displacement(x, &at);
                        d[z] = 0.0;
                        d.norm() < par.d0
                    })
                    .map(|x| x[z] + 0.5 * par.d0)
                    .fold(at[z], f64::max);
                vec![top]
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
