//! Froude scaling of a filter cutoff. With gravity the same at both scales, equal Froude
//! numbers u/√(gL) make times scale as √(L/g), so frequencies scale as √(g/L):
//! f = f_model √(L_model / L). The paper's 15 Hz (§4.2) is a flume-scale cutoff (Nakao et
//! al.'s experiment); at a prototype 1:λ larger it is 15/√λ Hz.

use super::PostError;

/// The cutoff at length scale `length` for a cutoff `f_model` at `length_model` (any common
/// length unit, e.g. girder heights).
pub fn froude_cutoff(f_model: f64, length_model: f64, length: f64) -> Result<f64, PostError> {
    for (name, value) in [
        ("model cutoff", f_model),
        ("model length", length_model),
        ("length", length),
    ] {
        if !(value > 0.0 && value.is_finite()) {
            return Err(PostError::NotPositive { name, value });
        }
    }
    Ok(f_model * (length_model / length).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flume_cutoff_at_other_scales() {
        // 1:25 (flume girder 0.1 m → 2.5 m prototype): 15/5 = 3 Hz; 1:1 unchanged; going to a
        // smaller model raises it (1:4 smaller → 30 Hz).
        assert!((froude_cutoff(15.0, 0.1, 2.5).unwrap() - 3.0).abs() < 1e-12);
        assert_eq!(froude_cutoff(15.0, 0.1, 0.1).unwrap(), 15.0);
        assert!((froude_cutoff(15.0, 0.1, 0.025).unwrap() - 30.0).abs() < 1e-12);
        // Round trip.
        let f = froude_cutoff(15.0, 0.1, 3.7).unwrap();
        assert!((froude_cutoff(f, 3.7, 0.1).unwrap() - 15.0).abs() < 1e-12);
    }

    #[test]
    fn non_positive_inputs_are_errors() {
        assert!(froude_cutoff(0.0, 1.0, 1.0).is_err());
        assert!(froude_cutoff(15.0, -1.0, 1.0).is_err());
        assert!(froude_cutoff(15.0, 1.0, f64::NAN).is_err());
    }
}
