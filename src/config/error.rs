//! The one error type of configuration loading; its Display is a single line naming the
//! file and line (or the `--set` override), the YAML path, and what was expected and got.

use std::fmt;
use std::path::PathBuf;

/// Where a problem is: a file (and line, when known) or a `--set` override.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Location {
    File { path: PathBuf, line: Option<usize> },
    Override(String),
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Location::File {
                path,
                line: Some(line),
            } => write!(f, "{}:{line}", path.display()),
            Location::File { path, line: None } => write!(f, "{}", path.display()),
            Location::Override(text) => write!(f, "--set {text}"),
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// The file could not be read.
    #[error("{}: cannot read: {source}", path.display())]
    Read {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// Malformed YAML; `message` is the parser's.
    #[error("{location}: {message}")]
    Syntax { location: Location, message: String },
    /// Well-formed YAML that does not fit the schema; `key` is the YAML path.
    #[error("{location}: {key}: {message}")]
    Invalid {
        location: Location,
        key: String,
        message: String,
    },
    /// A `--set PATH=VALUE` that cannot be parsed or applied.
    #[error("--set {text}: {message}")]
    Override { text: String, message: String },
}
