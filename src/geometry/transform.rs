//! Placing a mesh in the case: file units → metres, uniform scale, rotation, translation.
//!
//! x_case = R (u s x_file) + t, with u the unit factor (m 1, cm 0.01, mm 0.001), s the scale,
//! R = R_z(γ) R_y(β) R_x(α) for `rotate_deg: [α, β, γ]` — rotations about the fixed case axes,
//! x first, then y, then z (right-handed, counter-clockwise seen from the positive axis) — and
//! t the translation in metres.

/// Length units a mesh file may be written in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Units {
    Metre,
    Centimetre,
    Millimetre,
}

impl Units {
    /// The names a case file may use.
    pub const NAMES: &'static [&'static str] = &["m", "cm", "mm"];

    pub fn parse(name: &str) -> Option<Self> {
        match name {
            "m" => Some(Units::Metre),
            "cm" => Some(Units::Centimetre),
            "mm" => Some(Units::Millimetre),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Units::Metre => "m",
            Units::Centimetre => "cm",
            Units::Millimetre => "mm",
        }
    }

    /// Metres per file unit.
    pub fn factor(self) -> f64 {
        match self {
            Units::Metre => 1.0,
            Units::Centimetre => 0.01,
            Units::Millimetre => 0.001,
        }
    }
}

/// Where and how a mesh file sits in the case.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    pub units: Units,
    pub scale: f64,
    pub rotate_deg: [f64; 3],
    pub translate: [f64; 3],
}

impl Default for Placement {
    fn default() -> Self {
        Placement {
            units: Units::Metre,
            scale: 1.0,
            rotate_deg: [0.0; 3],
            translate: [0.0; 3],
        }
    }
}

impl Placement {
    /// R = R_z R_y R_x as a row-major matrix.
    pub fn rotation(&self) -> [[f64; 3]; 3] {
        let [a, b, c] = self.rotate_deg.map(f64::to_radians);
        let (sa, ca) = a.sin_cos();
        let (sb, cb) = b.sin_cos();
        let (sc, cc) = c.sin_cos();
        [
            [cc * cb, cc * sb * sa - sc * ca, cc * sb * ca + sc * sa],
            [sc * cb, sc * sb * sa + cc * ca, sc * sb * ca - cc * sa],
            [-sb, cb * sa, cb * ca],
        ]
    }

    /// Maps file coordinates to case coordinates [m].
    pub fn apply(&self, points: &mut [[f64; 3]]) {
        let r = self.rotation();
        let f = self.units.factor() * self.scale;
        for p in points.iter_mut() {
            let x = p.map(|c| c * f);
            *p = std::array::from_fn(|i| {
                r[i][0] * x[0] + r[i][1] * x[1] + r[i][2] * x[2] + self.translate[i]
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_order_is_x_then_y_then_z_about_fixed_axes() {
        // x̂ rotated 90° about x stays x̂, then 90° about y becomes −ẑ, then 90° about z stays.
        let p = Placement {
            rotate_deg: [90.0, 90.0, 90.0],
            ..Default::default()
        };
        let mut pts = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        p.apply(&mut pts);
        let near = |a: [f64; 3], b: [f64; 3]| (0..3).all(|k| (a[k] - b[k]).abs() < 1e-12);
        assert!(near(pts[0], [0.0, 0.0, -1.0]), "{:?}", pts[0]);
        // ŷ → ẑ (about x) → ẑ·: about y ẑ → x̂, about z x̂ → ŷ.
        assert!(near(pts[1], [0.0, 1.0, 0.0]), "{:?}", pts[1]);
    }

    #[test]
    fn millimetres_scale_and_translation() {
        let p = Placement {
            units: Units::Millimetre,
            scale: 2.0,
            translate: [1.0, 0.0, 0.0],
            ..Default::default()
        };
        let mut pts = [[500.0, 250.0, -1000.0]];
        p.apply(&mut pts);
        assert_eq!(pts[0], [2.0, 0.5, -2.0]);
    }
}
