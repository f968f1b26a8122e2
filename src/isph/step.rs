//! One ISPH step from n to n+1 (DESIGN §2, paper §2.2):
//! 1. predictor u* (viscosity, SPS, gravity);  2. summation density ρ* and free surface;
//! 3. PPE (eq. 4) with the wall rows (eq. 16), BiCGSTAB;  4. corrector u^{n+1} = u* − Δt∇p/ρ₀,
//!    r^{n+1} = rⁿ + Δt [(1 + θ) u^{n+1} − θ uⁿ];  5. optional shifting;  then the next Δt.
//!
//! The position update's θ: with the pressure of rⁿ acting as an explicit force, a surface
//! wave of frequency ω is amplified by 1 − θω²Δt²/2 per step (in energy) — θ = −½ (the
//! trapezoid (uⁿ + u^{n+1})/2 of DESIGN §2) amplifies, θ = 0 (symplectic Euler) is neutral,
//! θ = ½ (default) damps; measured on the still tank in ARCHITECTURE.md.

use super::contact;
use super::{
    corrector, density, health, ppe, predictor, shifting, sps, timestep, BlowUpError, Coupler,
    Neighborhood, Params, State, WallForce,
};
use crate::boundary;
use crate::linalg::{bicgstab_reusing, CsrMatrix, Preconditioners, SolveOptions};
use crate::Vector;
use rayon::prelude::*;
use std::time::Instant;

/// Wall-clock seconds per phase of one step.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PhaseTimes {
    pub neighbors: f64,
    pub assembly: f64,
    pub solve: f64,
    pub rest: f64,
}

impl std::ops::AddAssign for PhaseTimes {
    fn add_assign(&mut self, o: Self) {
        self.neighbors += o.neighbors;
        self.assembly += o.assembly;
        self.solve += o.solve;
        self.rest += o.rest;
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct StepReport {
    pub dt: f64,
    pub alpha: f64,
    /// BiCGSTAB iterations, summed over the coupling's sub-iterations.
    pub iterations: usize,
    /// Pressure solves of the coupling's sub-iterations (0 without moving bodies).
    pub sub_iterations: usize,
    /// Whether the sub-iterations met their tolerance (true without moving bodies); set by
    /// the caller that owns the coupler (`Simulation::step`).
    pub coupling_converged: bool,
    pub residual: f64,
    pub converged: bool,
    /// Largest compression max(ρ*/ρ_ref − 1, 0) over the fluid particles.
    pub density_error: f64,
    pub u_max: f64,
    /// The Δt limit of the next step (checked against a fixed Δt).
    pub dt_limit: f64,
    /// Fluid particles the wall contact put back (contact.rs): the penetration count.
    pub wall_contacts: usize,
    /// Water particles left in a gap too narrow for them (contact::SQUEEZE_GAP), deleted at
    /// the step's end.
    pub squeezed: usize,
    pub times: PhaseTimes,
}

fn elapsed(t: &mut Instant) -> f64 {
    let s = t.elapsed().as_secs_f64();
    *t = Instant::now();
    s
}

/// One step; with a coupler, also the fluid's force on each of its bodies, evaluated with the
/// step's neighbours, uⁿ and p^{n+1} (the load that drives the body over the step), after the
/// sub-iterations that make the bodies' wall accelerations agree with it.
pub fn step<const D: usize>(
    par: &Params<D>,
    st: &mut State<D>,
    coupler: Option<&mut dyn Coupler<D>>,
) -> Result<(StepReport, Vec<WallForce<D>>), BlowUpError> {
    let dt = st.dt;
    let nf = st.fluid.len();
    let mut times = PhaseTimes::default();
    let mut clock = Instant::now();

    // 1. Predictor, with every operator of the step evaluated at rⁿ.
    let nb = Neighborhood::for_fluid(par, &st.fluid, &st.walls);
    times.neighbors += elapsed(&mut clock);
    boundary::update_velocities(par, &nb, &mut st.walls, &st.fluid.vel);
    let (nu_t, shear) = sps::viscosities(par, &nb, &st.fluid.vel, &st.walls);
    st.nu_t = nu_t;
    let (mut u_star, f_max) = predictor::predict(
        par,
        &nb,
        &st.fluid.vel,
        &st.walls,
        &st.nu_t,
        shear.as_ref(),
        dt,
    );
    if let Some(buffer) = &par.inflow {
        buffer.impose(&st.fluid.pos, &par.accel, dt, &mut u_star);
    }

    // 2. Density and free surface at rⁿ (the density term of eq. 4 corrects accumulated
    // compression; see ARCHITECTURE.md for why not at r* = rⁿ + Δt u*).
    boundary::update_divergence_velocities(par, &nb, &mut st.walls, &u_star);
    let (rho, surface) = density::density_and_surface(par, &nb, &st.walls);
    let alpha = par.alpha(dt);
    st.walls.f_marker = boundary::marker_accel(par, &nb, &st.walls, &st.fluid.vel, &u_star, dt);

    // 3. PPE.
    // The pressure gradient the consistency term of the Laplacian needs, estimated by the
    // explicit force ρ₀ f = ρ₀ (u* − uⁿ)/Δt: exact at rest, and free of the feedback of a lagged
    // ∇pⁿ, which was measured to destabilise the free surface (ARCHITECTURE.md).
    let f_est: Vec<Vector<D>> = (0..nf)
        .map(|i| (u_star[i] - st.fluid.vel[i]) / dt)
        .collect();
    let system = ppe::assemble(
        par, &nb, &u_star, &st.walls, &rho, &f_est, &surface, alpha, dt,
    );
    let rhs: Vec<f64> = system.rows.iter().map(|r| r.1).collect();
    let a = CsrMatrix::from_rows(
        nf + st.walls.len(),
        system.rows.into_iter().map(|r| r.0).collect(),
    );
    times.assembly += elapsed(&mut clock);
    let mut p: Vec<f64> = st
        .fluid
        .p
        .iter()
        .chain(st.walls.p.iter())
        .copied()
        .collect();
    let options = SolveOptions {
        tolerance: par.solver.tolerance,
        max_iterations: par.solver.max_iterations,
        preconditioner: par.solver.preconditioner,
        ilu_parts: par.solver.ilu_parts,
    };
    let mut rhs = rhs;
    // The coupling's δp solves below have the same matrix: its factorisation is built once.
    let mut preconditioners = Preconditioners::default();
    let mut solve = bicgstab_reusing(&a, &rhs, &mut p, &options, &mut preconditioners);
    let mut iterations = solve.iterations;
    let mut loads = Vec::new();
    let mut sub_iterations = 0;
    if let Some(c) = coupler {
        let points = c.load_points(&st.bodies);
        loop {
            sub_iterations += 1;
            // The pressure part of each load is the surface integral at the body's face over
            // its wet walls (coupling::face: the pair forces' sum over a turned corner is not
            // the integral of a linear pressure), the viscous part the pair forces'.
            let faces = c.pressure_loads(par, &st.bodies, &st.walls, &p[nf..]);
            loads = points
                .iter()
                .zip(&faces)
                .map(|((solid, centre), (f, m))| {
                    let (pair, pressure) = super::wall_forces(
                        par,
                        &nb,
                        &p,
                        &st.fluid.vel,
                        &st.walls,
                        &st.walls.vel_visc,
                        &st.nu_t,
                        shear.as_ref(),
                        *solid,
                        centre,
                    );
                    // The wet walls' pressure by the face integral, the dry walls' (pressed
                    // by the water's first droplets) by their pairs, which carry no more than
                    // the droplets' momentum.
                    let (wet, dry) = (pressure.wet, pressure.dry);
                    WallForce {
                        pressure: *f + dry.0,
                        viscous: pair.viscous,
                        moment: [0, 1, 2].map(|k| pair.moment[k] - wet.1[k] + m[k]),
                    }
                })
                .collect();
            if c.relax(&st.bodies, &mut st.walls, &loads, dt) {
                break;
            }
            // Only the wall rows' right-hand sides (the Neumann jumps) depend on a_w. The
            // change of pressure is solved for on its own, A δp = δb, so that the solver's
            // relative tolerance applies to the change: a small change of a_w, relative to the
            // whole right-hand side, is below the tolerance of a warm-started full solve,
            // which returned the old pressure unchanged (a body turning on one anchor then
            // felt no rotational added mass at all).
            let mut delta = vec![0.0; rhs.len()];
            for (w, row) in boundary::pressure_rows(par, &nb, &st.walls)
                .into_iter()
                .enumerate()
            {
                delta[nf + w] = row.1 - rhs[nf + w];
                rhs[nf + w] = row.1;
            }
            let mut dp = vec![0.0; rhs.len()];
            solve = bicgstab_reusing(&a, &delta, &mut dp, &options, &mut preconditioners);
            for (p, d) in p.iter_mut().zip(&dp) {
                *p += d;
            }
            iterations += solve.iterations;
        }
    }
    times.solve += elapsed(&mut clock);

    // 4. Corrector and positions.
    let grad = corrector::pressure_accel(par, &nb, &p, &st.walls);
    let u_new: Vec<Vector<D>> = (0..nf)
        .into_par_iter()
        .map(|i| u_star[i] - grad[i] * dt)
        .collect();
    let theta = par.position_theta;
    let mut pos_new: Vec<Vector<D>> = (0..nf)
        .into_par_iter()
        .map(|i| st.fluid.pos[i] + (u_new[i] * (1.0 + theta) - st.fluid.vel[i] * theta) * dt)
        .collect();

    // 5. Shifting.
    if let Some(cfg) = &par.shifting {
        let dr = shifting::shift(par, cfg, &nb, &u_new, &surface, dt);
        for (x, d) in pos_new.iter_mut().zip(dr) {
            *x += d;
        }
    }
    // The force limit's |a|_max (DESIGN §2) is the particles' whole acceleration, pressure
    // included, (u^{n+1} − uⁿ)/Δt before the wall contact's velocity clips, and never below
    // the explicit part's.
    let f_max = f_max.max(crate::reduce::max(nf, |i| {
        (u_new[i] - st.fluid.vel[i]).norm() / dt
    }));
    let mut u_new = u_new;
    st.pressure_accel = grad;
    let contacts = contact::apply(par, &nb, &st.walls, &mut pos_new, &mut u_new);
    let wall_contacts = contacts.moved;
    st.squeezed = contacts.squeezed;
    st.squeezed
        .retain(|&i| st.fluid.body[i as usize] == crate::particles::WATER);
    if let Some(buffer) = &par.inflow {
        buffer.carry(&st.fluid.pos, dt, &mut pos_new, &mut u_new);
    }
    for x in pos_new.iter_mut() {
        *x = par.periodic.wrap(x);
    }

    let density_error = crate::reduce::max(nf, |i| density::compression(par, rho[i]));
    st.fluid.pos = pos_new;
    st.fluid.vel = u_new;
    st.walls.p = p.split_off(nf);
    st.fluid.p = p;
    st.fluid.rho = rho;
    st.fluid.free_surface = surface;

    st.time += dt;
    st.step += 1;
    st.f_max = f_max;

    let u_max = crate::reduce::max(nf, |i| st.fluid.vel[i].norm());
    let nu_max = par.nu + crate::reduce::max(nf, |i| st.nu_t[i]);
    let nu_max = shear.map_or(nu_max, |s| nu_max.max(s.max_nu()));
    let dt_limit = timestep::limit(par, u_max, nu_max, f_max);
    st.dt = par.time_step.fixed.unwrap_or(dt_limit);
    times.rest += elapsed(&mut clock);

    health::check(par, st, density_error, u_max)?;
    if !solve.residual.is_finite() {
        return Err(BlowUpError {
            event: health::BLOW_UP,
            step: st.step,
            time: st.time,
            quantity: "pressure solve".into(),
            detail: format!(
                "residual is {} after {} iterations",
                solve.residual, solve.iterations
            ),
            cause: "NaN or inf in the PPE: an unstable Δt or a degenerate particle configuration"
                .into(),
        });
    }
    let report = StepReport {
        dt,
        alpha,
        iterations,
        sub_iterations,
        coupling_converged: true,
        residual: solve.residual,
        converged: solve.converged,
        density_error,
        u_max,
        dt_limit,
        wall_contacts,
        squeezed: st.squeezed.len(),
        times,
    };
    Ok((report, loads))
}
