//! Errors of the design formulas: an input outside the formula's range.

/// Why a design formula cannot be evaluated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DesignError {
    #[error("{name} must be positive and finite, got {value}")]
    NotPositive { name: &'static str, value: f64 },
    #[error(
        "width/depth ratio B/D = {0} is below 1, where the JRA drag coefficient is not defined"
    )]
    RatioBelowOne(f64),
}

/// `value` if it is positive and finite.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, DesignError> {
    if value > 0.0 && value.is_finite() {
        Ok(value)
    } else {
        Err(DesignError::NotPositive { name, value })
    }
}
