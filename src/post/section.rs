//! A second-order section (biquad) H(z) = (b0 + b1 z⁻¹ + b2 z⁻²)/(1 + a1 z⁻¹ + a2 z⁻²), run in
//! transposed direct form II (Oppenheim & Schafer, Discrete-Time Signal Processing, ch. 6).
//! Cascading sections keeps a high-order filter stable where one direct-form polynomial would
//! lose its poles to round-off. A first-order section has b2 = a2 = 0.

use nalgebra::Complex;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// Numerator b0, b1, b2.
    pub b: [f64; 3],
    /// Denominator 1, a1, a2 (a0 = 1).
    pub a: [f64; 3],
}

impl Section {
    /// The frequency response at ω (radians per sample).
    pub fn response(&self, omega: f64) -> Complex<f64> {
        let z1 = Complex::from_polar(1.0, -omega);
        let z2 = z1 * z1;
        let num = self.b[0] + z1 * self.b[1] + z2 * self.b[2];
        let den = self.a[0] + z1 * self.a[1] + z2 * self.a[2];
        num / den
    }

    /// The gain at ω = 0.
    pub fn dc_gain(&self) -> f64 {
        self.b.iter().sum::<f64>() / self.a.iter().sum::<f64>()
    }

    /// Filter `x` in place from the steady state of its first sample x₀ (the state in which
    /// a constant x₀ gives the constant output G x₀, scipy's `lfilter_zi`). By linearity that
    /// is the deviation x − x₀ filtered from rest plus G x₀, which is how it is computed: the
    /// round-off then scales with the deviation, not with the mean (a constant 7.5 through
    /// N = 2, f_c/f_s = 0.002 forward and backward, 40 samples: off by 2.8e-12 from the explicit
    /// steady state, exact this way).
    pub fn run_steady(&self, x: &mut [f64]) {
        let Some(&x0) = x.first() else { return };
        x.iter_mut().for_each(|v| *v -= x0);
        self.run(x, [0.0; 2]);
        let y0 = self.dc_gain() * x0;
        x.iter_mut().for_each(|v| *v += y0);
    }

    /// Filter `x` in place from state `z` (transposed direct form II).
    pub fn run(&self, x: &mut [f64], mut z: [f64; 2]) {
        let [b0, b1, b2] = self.b;
        let [_, a1, a2] = self.a;
        for v in x.iter_mut() {
            let input = *v;
            let y = b0 * input + z[0];
            z[0] = b1 * input - a1 * y + z[1];
            z[1] = b2 * input - a2 * y;
            *v = y;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const S: Section = Section {
        b: [0.2, 0.4, 0.2],
        a: [1.0, -0.5, 0.3],
    };

    #[test]
    fn steady_start_holds_a_constant() {
        let mut x = vec![3.0; 50];
        S.run_steady(&mut x);
        let g = S.dc_gain() * 3.0;
        assert!(x.iter().all(|v| (v - g).abs() < 1e-15), "{x:?}");
        // From rest the same input starts at b0·x, not at the steady value.
        let mut y = vec![3.0; 2];
        S.run(&mut y, [0.0; 2]);
        assert!((y[0] - 0.6).abs() < 1e-15);
    }

    #[test]
    fn steady_start_is_the_explicit_steady_state() {
        // The state of a constant x₀ from the difference equation: z2 = b2 x₀ − a2 y₀,
        // z1 = b1 x₀ − a1 y₀ + z2 with y₀ = G x₀; any input then filters alike.
        let x: Vec<f64> = (0..30).map(|k| 2.0 + (k as f64 * 0.7).sin()).collect();
        let y0 = S.dc_gain() * x[0];
        let z2 = S.b[2] * x[0] - S.a[2] * y0;
        let mut explicit = x.clone();
        S.run(&mut explicit, [S.b[1] * x[0] - S.a[1] * y0 + z2, z2]);
        let mut steady = x;
        S.run_steady(&mut steady);
        for (a, b) in explicit.iter().zip(&steady) {
            assert!((a - b).abs() < 1e-14, "{a} vs {b}");
        }
    }

    #[test]
    fn impulse_response_is_the_difference_equation() {
        let s = Section {
            b: [1.0, 2.0, 1.0],
            a: [1.0, -0.5, 0.25],
        };
        let mut x = vec![1.0, 0.0, 0.0, 0.0];
        s.run(&mut x, [0.0; 2]);
        // y0 = 1, y1 = 2 + 0.5, y2 = 1 + 0.5·2.5 − 0.25, y3 = 0.5·2 − 0.25·2.5.
        let want = [1.0, 2.5, 2.0, 0.375];
        for (a, b) in x.iter().zip(want) {
            assert!((a - b).abs() < 1e-15, "{x:?}");
        }
    }
}
