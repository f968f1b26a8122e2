//! The constant parameters of a run, resolved once from the case (DESIGN §2 defaults).

use crate::config::model::{
    BlowUp, BoundaryKind, Case, FreeSurface, Relaxation, Shifting, Solver, TimeStep, Turbulence,
};
use crate::kernel::Kernel;
use crate::neighbors::Periodicity;
use crate::Vector;

/// The discrete pressure gradient of the corrector.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GradientForm {
    /// ∇p_i/ρ₀ = Σ_j V (p_i + p_j) ∇W_ij / ρ₀: pairwise antisymmetric, so fluid–wall forces
    /// balance exactly (DESIGN §2, forces on bodies).
    Symmetric,
    /// ∇p_i/ρ₀ = Σ_j V (p_j − p_i) ∇W_ij / ρ₀: exact for a constant field.
    Difference,
    /// The difference form with the kernel-gradient correction L_i = [Σ_j V x_ji ⊗ ∇W_ij]⁻¹
    /// (Bonet & Lok 1999): exact for a linear field, also where the support is truncated at
    /// the free surface, so surface particles feel the full hydrostatic gradient.
    Corrected,
}

#[derive(Debug, Clone)]
pub struct Params<const D: usize> {
    pub kernel: Kernel,
    pub d0: f64,
    /// Neighbour-list radius: the kernel support.
    pub radius: f64,
    /// ρ₀ of the fluid.
    pub rho0: f64,
    /// Summation density of a full lattice, the reachable reference of the density term:
    /// ρ_ref = m Σ_lattice W (DESIGN §2, "use the initial summation density as reference").
    pub rho_ref: f64,
    /// Particle mass m = ρ₀ d₀^D.
    pub mass: f64,
    /// Particle volume V = m/ρ_ref, used by every SPH sum (Σ V W = 1 on the lattice).
    pub volume: f64,
    pub nu: f64,
    /// Gravity plus body force, as an acceleration.
    pub accel: Vector<D>,
    pub beta: f64,
    pub boundary: BoundaryKind,
    pub relaxation: Relaxation,
    pub position_theta: f64,
    pub density_dead_band: f64,
    pub turbulence: Turbulence,
    pub smagorinsky: f64,
    /// Whether the no-slip part of the walls' shear follows the log law (isph::wall_law).
    pub wall_law: bool,
    pub free_surface: FreeSurface,
    pub shifting: Option<Shifting>,
    pub solver: Solver,
    pub time_step: TimeStep,
    pub blow_up: BlowUp,
    pub periodic: Periodicity<D>,
    pub domain_lo: Vector<D>,
    pub domain_hi: Vector<D>,
    /// Whether no free surface can fix the pressure level (periodic closed channel): one
    /// pressure is then pinned to zero in the PPE.
    pub pin_pressure: bool,
    pub gradient: GradientForm,
    /// How hard the water must press on a dry wall for it to bear (`WallSet::bears`):
    /// |g|/2 (ARCHITECTURE departure 6).
    pub bear_hold: f64,
    /// κ of the symmetric pressure pairs on a flat lattice face (isph::forces).
    pub face_flux: f64,
    /// The inflow buffer (`inflow:`), if the case has one.
    pub inflow: Option<crate::scenario::inflow::Buffer<D>>,
    /// x of the outflow plane (`outflow:`), if the case has one.
    pub outflow: Option<f64>,
    /// ρ_s of each PMS body, by its `FluidSet::body` tag (the order of coupling::body_order).
    pub pms_density: Vec<f64>,
}

/// Σ_lattice W(|x_k|) over a full lattice of spacing d0 around a lattice point.
pub fn lattice_kernel_sum<const D: usize>(kernel: &Kernel, d0: f64) -> f64 {
    let n = (kernel.support() / d0).ceil() as i64 + 1;
    let mut s = 0.0;
    let mut idx = [-n; 3];
    loop {
        let mut r2 = 0.0;
        for &i in idx.iter().take(D) {
            r2 += (i as f64 * d0).powi(2);
        }
        s += kernel.w(r2.sqrt());
        let mut k = 0;
        loop {
            if k == D {
                return s;
            }
            idx[k] += 1;
            if idx[k] <= n {
                break;
            }
            idx[k] = -n;
            k += 1;
        }
    }
}

impl<const D: usize> Params<D> {
    pub fn from_case(case: &Case) -> Self {
        let r = &case.resolution;
        let h = r.h_over_d0 * r.d0;
        let kernel = Kernel::new(r.kernel, h, D);
        let rho0 = case.fluid.density;
        let mass = rho0 * r.d0.powi(D as i32);
        let rho_ref = mass * lattice_kernel_sum::<D>(&kernel, r.d0);
        let mut accel = Vector::<D>::from_iterator(case.fluid.body_force.iter().copied());
        accel[D - 1] -= case.fluid.gravity;
        let v = |c: &[f64]| Vector::<D>::from_iterator(c.iter().copied());
        let (lo, hi) = (v(&case.domain.min), v(&case.domain.max));
        let mut axes = [None; D];
        for &a in &case.domain.periodic {
            axes[a] = Some((lo[a], hi[a]));
        }
        let s = &case.simulate;
        let mut par = Params {
            kernel,
            d0: r.d0,
            radius: kernel.support(),
            rho0,
            rho_ref,
            mass,
            volume: mass / rho_ref,
            nu: case.fluid.viscosity,
            accel,
            beta: s.beta,
            boundary: s.boundary,
            relaxation: s.relaxation,
            position_theta: s.position_theta,
            density_dead_band: s.density_dead_band,
            turbulence: s.turbulence,
            smagorinsky: s.smagorinsky,
            wall_law: s.wall_model == crate::config::model::WallModel::LogLaw,
            free_surface: s.free_surface,
            shifting: s.shifting,
            solver: s.solver,
            time_step: s.time_step,
            blow_up: s.blow_up,
            periodic: Periodicity { axes },
            domain_lo: lo,
            domain_hi: hi,
            pin_pressure: !case.domain.periodic.is_empty()
                && case.walls.iter().all(|w| {
                    !matches!(w, crate::config::model::Solid::Tank { open_top: true, .. })
                }),
            gradient: GradientForm::Corrected,
            bear_hold: 0.5 * accel.norm(),
            face_flux: 1.0,
            inflow: crate::scenario::inflow::Buffer::from_case(
                case,
                &crate::scenario::lattice::<D>(case),
                kernel.support(),
                rho0,
                -accel[D - 1],
            ),
            outflow: case.outflow.map(|o| o.x),
            pms_density: crate::coupling::body_order(case)
                .1
                .into_iter()
                .map(|k| {
                    case.bodies[k]
                        .as_ref()
                        .expect("body_order lists bodies")
                        .density
                })
                .collect(),
        };
        par.face_flux = super::forces::lattice_face_flux(&par);
        par
    }

    /// α for a step of length dt (eq. 4; DESIGN §2: α = Δt/τ under adaptive Δt).
    pub fn alpha(&self, dt: f64) -> f64 {
        match self.relaxation {
            Relaxation::Alpha(a) => a,
            Relaxation::Tau(tau) => (dt / tau).min(1.0),
        }
    }
}
