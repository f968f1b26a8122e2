//! Configuration: raw YAML structs, validation, and the typed model.
pub mod model;
