//! The design-code estimates for one girder in a flow of speed U, each paired with the
//! simulated force component it estimates.
//!
//! FEMA P-646's building formulas are applied to the girder as follows (our reading, not the
//! code's): drag (Eq. 6-5) with B = the span and (h u²) = D U², i.e. the flow depth the girder
//! meets is its own depth D; surge (Eq. 6-7) 1.5 times that; buoyancy (Eq. 6-4) with
//! A_f = B × span and h_b = D, i.e. the girder's bounding box fully submerged (no voids, no
//! trapped air). ρ_s = 1.1 ρ as in the edition reproduced.

use super::{fema, jra, DesignError};

/// The girder and the flow.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Girder {
    /// B, along the flow [m].
    pub width: f64,
    /// D [m].
    pub depth: f64,
    /// The length the force acts on [m] (1 for forces per metre).
    pub span: f64,
}

/// One estimate and the simulated component it is compared with (`Fx` or `Fz`).
#[derive(Debug, Clone, PartialEq)]
pub struct Estimate {
    pub formula: &'static str,
    /// N (N/m for span 1).
    pub value: f64,
    pub component: &'static str,
    pub note: String,
}

/// JRA drag, FEMA drag, surge and buoyancy for `girder` in water of `density` at `speed`.
pub fn estimates(
    girder: &Girder,
    density: f64,
    g: f64,
    speed: f64,
) -> Result<Vec<Estimate>, DesignError> {
    let Girder { width, depth, span } = *girder;
    let ratio = width / depth;
    let cd = jra::drag_coefficient(ratio)?;
    let rho_s = fema::SEDIMENT_DENSITY_RATIO * density;
    let fema_drag = fema::drag(rho_s, fema::DRAG_COEFFICIENT, span, depth * speed * speed)?;
    Ok(vec![
        Estimate {
            formula: "JRA drag",
            value: jra::girder_drag(density, speed, width, depth, span)?,
            component: "Fx",
            note: format!(
                "C_D = {cd:.3} at B/D = {ratio:.3} (derived from the JRA wind-load table)"
            ),
        },
        Estimate {
            formula: "FEMA P-646 drag",
            value: fema_drag,
            component: "Fx",
            note: "Eq. 6-5 with C_d = 2 and h u^2 = D U^2 and rho_s = 1.1 rho".into(),
        },
        Estimate {
            formula: "FEMA P-646 surge",
            value: fema::surge(fema_drag),
            component: "Fx",
            note: "Eq. 6-7: 1.5 times the drag".into(),
        },
        Estimate {
            formula: "FEMA P-646 buoyancy",
            value: fema::buoyancy(rho_s, g, width * span, depth)?,
            component: "Fz",
            note: "Eq. 6-4 with A_f = B span and h_b = D (bounding box submerged)".into(),
        },
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn estimates_of_a_model_girder() {
        let g = Girder {
            width: 0.2,
            depth: 0.05,
            span: 1.0,
        };
        let e = estimates(&g, 1000.0, 9.81, 2.2).unwrap();
        let v: Vec<f64> = e.iter().map(|x| x.value).collect();
        // ½ρ 1.7 U² D; ½ 1.1ρ 2 D U²; 1.5 ×; 1.1ρ g B D.
        let expected = [205.7, 266.2, 399.3, 107.91];
        for (a, b) in v.iter().zip(expected) {
            assert!((a - b).abs() < 1e-9, "{v:?}");
        }
        assert!(estimates(&Girder { width: 0.01, ..g }, 1000.0, 9.81, 2.2).is_err());
    }
}
