//! Drag on a girder after the Japanese highway-bridge specification (JRA, Specifications for
//! Highway Bridges Part I), as Kosa et al. use it for tsunami: F_H = ½ ρ_w C_D U² A_h.
//!
//! **The drag coefficient is derived, not quoted.** The specification tabulates a wind load
//! W = (4.0 − 0.2 B/D) D ≥ 6 kN/m for 1 ≤ B/D < 8 and W = 2.4 D for B/D ≥ 8. Dividing it by
//! the design wind pressure q G = ½ · 1.23 kg/m³ · (40 m/s)² · 1.9 = 1.87 kN/m² (design wind
//! speed, air density and gust factor recalled by the compiler of the data, not read) gives
//! 2.14 − 0.107 B/D and 1.28, which the data file rounds to C_D = 2.1 − 0.1 B/D and 1.3
//! (`tests/data/design/design_formulas_tsunami_bridge.csv`, confidence "medium"). The
//! rounded form is the one used here; it is continuous at B/D = 8.

use super::error::{positive, DesignError};

/// C_D(B/D) = 2.1 − 0.1 B/D for 1 ≤ B/D < 8, 1.3 for B/D ≥ 8 (B the girder's width along
/// the flow, D its depth). Below B/D = 1 the table does not apply: an error.
pub fn drag_coefficient(width_over_depth: f64) -> Result<f64, DesignError> {
    let r = positive("width/depth ratio B/D", width_over_depth)?;
    if r < 1.0 {
        Err(DesignError::RatioBelowOne(r))
    } else if r < 8.0 {
        Ok(2.1 - 0.1 * r)
    } else {
        Ok(1.3)
    }
}

/// F = ½ ρ C_D U² A [N] for density ρ [kg/m³], speed U [m/s] and projected area A [m²]
/// (in 2D: the depth D per metre of span, giving N/m).
pub fn drag_force(density: f64, cd: f64, speed: f64, area: f64) -> Result<f64, DesignError> {
    positive("density", density)?;
    positive("drag coefficient", cd)?;
    positive("area", area)?;
    if !speed.is_finite() {
        return Err(DesignError::NotPositive {
            name: "speed",
            value: speed,
        });
    }
    Ok(0.5 * density * cd * speed * speed * area)
}

/// The JRA drag on a girder of width B and depth D [m] per `span` metres in a flow of speed U.
pub fn girder_drag(
    density: f64,
    speed: f64,
    width: f64,
    depth: f64,
    span: f64,
) -> Result<f64, DesignError> {
    let cd = drag_coefficient(positive("width", width)? / positive("depth", depth)?)?;
    drag_force(density, cd, speed, depth * positive("span", span)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coefficient_of_the_width_depth_ratio() {
        let cd = |r| drag_coefficient(r).unwrap();
        assert!((cd(1.0) - 2.0).abs() < 1e-12);
        assert!((cd(4.0) - 1.7).abs() < 1e-12);
        // Continuous at B/D = 8, constant beyond.
        assert!((cd(8.0 - 1e-12) - 1.3).abs() < 1e-9);
        assert_eq!(cd(8.0), 1.3);
        assert_eq!(cd(20.0), 1.3);
        assert_eq!(drag_coefficient(0.5), Err(DesignError::RatioBelowOne(0.5)));
        assert!(drag_coefficient(f64::NAN).is_err());
    }

    #[test]
    fn drag_of_a_model_girder() {
        // The paper's flume-scale bore: 2.20 m/s on a girder 0.2 m wide, 0.05 m deep (B/D = 4,
        // C_D = 1.7): ½ · 1000 · 1.7 · 2.2² · 0.05 = 205.7 N per metre of span.
        let f = girder_drag(1000.0, 2.2, 0.2, 0.05, 1.0).unwrap();
        assert!((f - 205.7).abs() < 1e-9, "{f}");
        assert!(girder_drag(1000.0, 2.2, 0.2, 0.0, 1.0).is_err());
    }
}
