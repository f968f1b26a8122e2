//! Configuration: YAML case and pipeline files → the validated [`model`].
//!
//! The YAML is parsed into a [`tree`] that remembers lines, `--set` overrides edit that tree,
//! [`raw`] serde structs are deserialised from it, and the validator builds the model. Every
//! error is a [`ConfigError`] naming the file and line (or override) and the YAML path.

mod body;
mod check;
mod de;
mod domain;
mod error;
mod mesh;
pub mod model;
mod open;
mod overrides;
mod path;
mod post;
mod raw;
mod region;
mod scalar;
mod simulate;
mod tree;
mod validate;

pub use error::{ConfigError, Location};
pub use overrides::{parse_override, Override};
pub use path::{Segment, YamlPath};

use check::Issue;
use std::path::Path;
use tree::{Node, Origin};

/// Loads and validates a case file, with `--set` overrides applied before validation.
pub fn load_case(path: &Path, overrides: &[Override]) -> Result<model::Case, ConfigError> {
    load_case_text(&read_text(path)?, path, overrides)
}

/// [`load_case`] of a case file's text; `path` is named in messages (and resolves nothing).
pub fn load_case_text(
    text: &str,
    path: &Path,
    overrides: &[Override],
) -> Result<model::Case, ConfigError> {
    let mut root = parse_tree(text, path)?;
    overrides::apply(&mut root, overrides)?;
    let blame = Blame {
        file: path,
        root: &root,
        overrides,
    };
    let raw: raw::Case = de::from_node(&root).map_err(|e| blame.de(e))?;
    validate::case(&raw, path).map_err(|issue| blame.issue(issue))
}

/// Loads a pipeline file; its case path is resolved against the pipeline file's folder.
pub fn load_pipeline(path: &Path) -> Result<model::Pipeline, ConfigError> {
    let root = read_tree(path)?;
    let blame = Blame {
        file: path,
        root: &root,
        overrides: &[],
    };
    let raw: raw::Pipeline = de::from_node(&root).map_err(|e| blame.de(e))?;
    let top = YamlPath::root();
    validate::version(&raw.version, &top.key("version")).map_err(|i| blame.issue(i))?;
    let case = path.parent().unwrap_or(Path::new("")).join(&raw.case);
    if !case.is_file() {
        let message = format!("case file not found: {}", case.display());
        return Err(blame.issue(Issue::new(&top.key("case"), message)));
    }
    let stages = raw
        .stages
        .unwrap_or_else(|| vec![model::StageName::Simulate]);
    if stages.is_empty() {
        let message = "expected at least one stage, got an empty list";
        return Err(blame.issue(Issue::new(&top.key("stages"), message)));
    }
    Ok(model::Pipeline {
        path: path.to_path_buf(),
        case,
        stages,
    })
}

fn read_text(path: &Path) -> Result<String, ConfigError> {
    std::fs::read_to_string(path).map_err(|source| ConfigError::Read {
        path: path.to_path_buf(),
        source,
    })
}

fn read_tree(path: &Path) -> Result<Node, ConfigError> {
    parse_tree(&read_text(path)?, path)
}

fn parse_tree(text: &str, path: &Path) -> Result<Node, ConfigError> {
    tree::parse(text).map_err(|e| ConfigError::Syntax {
        location: Location::File {
            path: path.to_path_buf(),
            line: e.line,
        },
        message: e.message,
    })
}

/// Turns a problem at a YAML path into a [`ConfigError`] with its file line or override.
struct Blame<'a> {
    file: &'a Path,
    root: &'a Node,
    overrides: &'a [Override],
}

impl Blame<'_> {
    fn issue(&self, issue: Issue) -> ConfigError {
        let location = match self.root.locate(&issue.path) {
            Origin::Line(line) => Location::File {
                path: self.file.to_path_buf(),
                line: Some(line),
            },
            Origin::Override(i) => Location::Override(self.overrides[i].text().to_owned()),
        };
        ConfigError::Invalid {
            location,
            key: issue.path.to_string(),
            message: issue.message,
        }
    }

    fn de(&self, error: de::DeError) -> ConfigError {
        self.issue(Issue {
            path: error.path.unwrap_or_default(),
            message: error.message,
        })
    }
}
