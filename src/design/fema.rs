//! FEMA P-646 (Guidelines for Design of Structures for Vertical Evacuation from Tsunamis)
//! tsunami forces, as printed in its Appendix C example
//! (`tests/data/design/fema_p646_tsunami_force_formulas_worked_example.csv`):
//!
//! - buoyancy F_b = ρ_s g A_f h_b (Eq. 6-4);
//! - hydrodynamic drag F_d = ½ ρ_s C_d B (h u²)_max, C_d = 2.0 (Eq. 6-5);
//! - (h u²)_max = g R² (0.125 − 0.235 z/R + 0.11 (z/R)²) (Eq. 6-6, R the design run-up
//!   elevation, z the ground elevation of the site);
//! - impulsive (surge) force F_s = 1.5 F_d (Eq. 6-7).
//!
//! ρ_s is the fluid density including sediment, 1.1 ρ_w in that edition (later editions use
//! 1.2 ρ_w). These are building formulas, not bridge-specific ones.

use super::error::{positive, DesignError};

/// FEMA P-646's drag coefficient (Eq. 6-5).
pub const DRAG_COEFFICIENT: f64 = 2.0;
/// ρ_s / ρ_w of the edition whose example is reproduced (seawater with sediment).
pub const SEDIMENT_DENSITY_RATIO: f64 = 1.1;
/// F_s / F_d (Eq. 6-7).
pub const SURGE_FACTOR: f64 = 1.5;

/// (h u²)_max [m³/s²] at ground elevation `z` for a design run-up elevation `runup` (Eq. 6-6).
pub fn hu2_max(g: f64, runup: f64, z: f64) -> Result<f64, DesignError> {
    positive("g", g)?;
    let r = positive("run-up elevation R", runup)?;
    let s = z / r;
    Ok(g * r * r * (0.125 - 0.235 * s + 0.11 * s * s))
}

/// F_d = ½ ρ_s C_d B (h u²) [N] (Eq. 6-5), B the width normal to the flow [m].
pub fn drag(rho_s: f64, cd: f64, width: f64, hu2: f64) -> Result<f64, DesignError> {
    positive("density", rho_s)?;
    positive("drag coefficient", cd)?;
    positive("width", width)?;
    positive("h u^2", hu2)?;
    Ok(0.5 * rho_s * cd * width * hu2)
}

/// F_s = 1.5 F_d (Eq. 6-7).
pub fn surge(drag: f64) -> f64 {
    SURGE_FACTOR * drag
}

/// F_b = ρ_s g A_f h_b [N] (Eq. 6-4): the weight of fluid displaced by area A_f [m²] over the
/// height h_b [m] (trapped air included).
pub fn buoyancy(rho_s: f64, g: f64, area: f64, height: f64) -> Result<f64, DesignError> {
    Ok(positive("density", rho_s)?
        * positive("g", g)?
        * positive("area", area)?
        * positive("height", height)?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    /// `quantity → value` of the worked example (comment lines and the header skipped).
    fn example() -> HashMap<String, f64> {
        let text = include_str!(
            "../../tests/data/design/fema_p646_tsunami_force_formulas_worked_example.csv"
        );
        text.lines()
            .filter(|l| !l.starts_with('#'))
            .skip(1)
            .map(|l| {
                let mut f = l.split(',');
                let q = f.next().unwrap().to_owned();
                (q, f.next().unwrap().parse().unwrap())
            })
            .collect()
    }

    #[test]
    fn fema_p646_worked_example() {
        let x = example();
        let v = |k: &str| x[k];
        // The printed values are rounded to the digits shown: (h u²)max 105 (3 figures), F_d
        // 1155 kN (from the rounded 105), F_s 1730 kN (3 figures: ±5 kN), F_b 540 kN (±0.5 kN).
        let hu2 = hu2_max(v("g"), v("R_runup"), v("z_ground")).unwrap();
        eprintln!("design: FEMA P-646 (h u^2)max = {hu2:.3} m3/s2 (printed 105)");
        assert!((hu2 - v("hu2_max_printed")).abs() <= 0.5, "{hu2}");
        let rho = v("rho_s");
        assert_eq!(rho, SEDIMENT_DENSITY_RATIO * 1000.0);
        let fd = drag(rho, v("Cd"), v("B_width"), v("hu2_max_printed")).unwrap() / 1e3;
        let fd_exact = drag(rho, DRAG_COEFFICIENT, v("B_width"), hu2).unwrap() / 1e3;
        let fs = surge(fd);
        let h_b = v("water_level_at_site") - v("floor_elevation");
        assert_eq!(h_b, v("h_b"));
        let fb = buoyancy(rho, v("g"), v("A_f_floor_panel"), h_b).unwrap() / 1e3;
        eprintln!(
            "design: FEMA P-646 F_d = {fd:.2} kN (unrounded (h u^2): {fd_exact:.2}), F_s = {fs:.2} kN, F_b = {fb:.2} kN; printed {} / {} / {}",
            v("Fd_printed"), v("Fs_printed"), v("Fb_printed")
        );
        assert!((fd - v("Fd_printed")).abs() <= 0.5, "F_d {fd}");
        // With the unrounded (h u²) the drag is 0.4 % lower: the rounding of 104.6 to 105.
        assert!(
            (fd_exact / v("Fd_printed") - 1.0).abs() < 0.005,
            "{fd_exact}"
        );
        assert!((fs - v("Fs_printed")).abs() <= 5.0, "F_s {fs}");
        assert!((fb - v("Fb_printed")).abs() <= 0.5, "F_b {fb}");
        let p = fb / v("A_f_floor_panel");
        assert!((p - v("pressure_buoyancy_printed")).abs() <= 0.05, "{p}");
    }

    #[test]
    fn bad_inputs_are_errors() {
        assert!(hu2_max(9.81, 0.0, 1.0).is_err());
        assert!(drag(1100.0, 2.0, -1.0, 100.0).is_err());
        assert!(buoyancy(1100.0, 9.81, 25.0, f64::INFINITY).is_err());
    }
}
