//! Errors of the post-processing functions.

/// Why a series could not be processed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PostError {
    #[error("a time series needs at least 2 samples, got {0}")]
    TooFewSamples(usize),
    #[error("{times} times but {values} values")]
    LengthMismatch { times: usize, values: usize },
    #[error("time {index} is not finite ({value})")]
    NonFiniteTime { index: usize, value: f64 },
    #[error("value {index} is not finite ({value})")]
    NonFiniteValue { index: usize, value: f64 },
    #[error("times are not strictly increasing at sample {index}: {before} then {after}")]
    NonMonotoneTime {
        index: usize,
        before: f64,
        after: f64,
    },
    #[error("the grid step must be positive and finite, got {0}")]
    BadStep(f64),
    #[error("Butterworth order must be 1 to 8, got {0}")]
    BadOrder(usize),
    #[error(
        "cutoff {cutoff} Hz must lie strictly between 0 and the Nyquist frequency {nyquist} Hz"
    )]
    BadCutoff { cutoff: f64, nyquist: f64 },
    #[error("{name} must be positive and finite, got {value}")]
    NotPositive { name: &'static str, value: f64 },
    #[error("forces table: {0}")]
    Table(String),
    #[error("forces table has no column {column:?} (columns: {columns})")]
    NoColumn { column: String, columns: String },
}
