//! A body released from rest in still water (issue 6): its first acceleration is set by its
//! added mass alone, which potential flow gives exactly for a circle.

mod common;

use washout::simulation::Simulation;

/// The 2000 kg/m³ cylinder of cases/released_cylinder_2d.yaml (force-based), released at the
/// centre of a 2 m tank: at its first step the water is at rest, so there is no drag and the
/// acceleration is the potential-flow one, (ρ_s − ρ_w) g / (ρ_s + ρ_w) = g/3 with the added
/// mass ρ_w π r² of a circle (Lamb 1932 §92); without the added mass it would be g/2, with
/// the acceleration lagged a step (no sub-iterations) the load would be the buoyancy alone.
/// This checks the moving wall's Neumann condition with a_w, the sub-iterations and the load
/// together. Bound 2 %: the tank's walls and surface 4.5 diameters away change the added mass
/// by under 1 % (a released box's first acceleration changed 0.7 % when the tank was doubled),
/// the polygon's area is the circle's to 0.07 %, and the sub-iterations stop when the body's
/// acceleration changes by under 10⁻³ of itself. Measured: +0.9 % at d₀ = 0.02 (10 particles
/// across), −0.2 % at d₀ = 0.01.
#[test]
fn released_cylinder_starts_with_the_added_mass_of_potential_flow() {
    for d0 in ["0.02", "0.01"] {
        let set = format!("resolution.d0={d0}");
        let case = common::case("released_cylinder_2d.yaml", &[&set]);
        let (rho_w, g) = (case.fluid.density, case.fluid.gravity);
        let rho_s = case.bodies[1]
            .as_ref()
            .expect("the cylinder is a body")
            .density;
        let expected = g * (rho_s - rho_w) / (rho_s + rho_w);
        let mut sim = Simulation::<2>::new(&case).unwrap();
        let v0 = sim.state.bodies[0].body.velocity;
        assert_eq!(v0.norm(), 0.0, "d0 {d0}: released from rest");
        let dt = sim.state.dt;
        sim.step().unwrap_or_else(|e| panic!("d0 {d0}: {e}"));
        let v = sim.state.bodies[0].body.velocity;
        let a = -v[1] / dt;
        let error = a / expected - 1.0;
        eprintln!(
            "d0 {d0}: Δt {dt:.4} s, first acceleration {a:.4} m/s² (g/3 = {expected:.4}): \
             {:+.2} %, horizontal {:.1e}",
            100.0 * error,
            v[0] / dt
        );
        assert!(error.abs() < 0.02, "d0 {d0}: {a} vs {expected}");
        // Symmetric about its vertical axis: no sideways start beyond what the sub-iterations'
        // tolerance (10⁻³ of the acceleration) and the pressure solve's leave (the still
        // submerged bodies' bound on the horizontal load, 1 %; measured 0.12 %).
        assert!((v[0] / dt).abs() < 1e-2 * expected, "d0 {d0}: {v:?}");
    }
}
