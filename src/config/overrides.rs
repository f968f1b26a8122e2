//! `--set PATH=VALUE` overrides, applied to the YAML tree before deserialisation so that
//! they are checked exactly like the file.

use super::error::ConfigError;
use super::path::{Segment, YamlPath};
use super::scalar::{resolve, Resolved};
use super::tree::{self, Entry, Node, Origin, Value};

/// One parsed `--set PATH=VALUE`.
#[derive(Debug, Clone, PartialEq)]
pub struct Override {
    text: String,
    path: YamlPath,
    value: Node,
}

impl Override {
    /// The override as given on the command line.
    pub fn text(&self) -> &str {
        &self.text
    }

    pub fn path(&self) -> &YamlPath {
        &self.path
    }
}

impl std::str::FromStr for Override {
    type Err = ConfigError;

    fn from_str(text: &str) -> Result<Self, ConfigError> {
        parse_override(text)
    }
}

/// Parses `PATH=VALUE`; VALUE is read as a YAML scalar or flow value (`0.8`, `dummy`, `[1, 2]`).
pub fn parse_override(text: &str) -> Result<Override, ConfigError> {
    let fail = |message: String| ConfigError::Override {
        text: text.to_owned(),
        message,
    };
    let (path, value) = text
        .split_once('=')
        .ok_or_else(|| fail("expected PATH=VALUE".into()))?;
    let path = YamlPath::parse(path.trim()).map_err(&fail)?;
    let value = tree::parse(value).map_err(|e| fail(format!("malformed value: {}", e.message)))?;
    Ok(Override {
        text: text.to_owned(),
        path,
        value,
    })
}

/// Applies the overrides in order; keys that are absent are created.
pub fn apply(root: &mut Node, overrides: &[Override]) -> Result<(), ConfigError> {
    for (index, item) in overrides.iter().enumerate() {
        let mut value = item.value.clone();
        value.mark_override(index);
        set(root, &item.path.0, value, index).map_err(|message| ConfigError::Override {
            text: item.text.clone(),
            message,
        })?;
    }
    Ok(())
}

fn set(node: &mut Node, path: &[Segment], value: Node, index: usize) -> Result<(), String> {
    let Some((first, rest)) = path.split_first() else {
        *node = value;
        return Ok(());
    };
    let is_null = matches!(&node.value, Value::Scalar { text, plain } if resolve(text, *plain) == Resolved::Null);
    if is_null {
        node.value = Value::Map(Vec::new());
    }
    match (first, &mut node.value) {
        (Segment::Key(key), Value::Map(entries)) => {
            let slot = match entries.iter().position(|entry| &entry.key == key) {
                Some(at) => &mut entries[at].value,
                None => {
                    entries.push(Entry {
                        key: key.clone(),
                        key_origin: Origin::Override(index),
                        value: Node::null(Origin::Override(index)),
                    });
                    &mut entries.last_mut().expect("just pushed").value
                }
            };
            set(slot, rest, value, index)
        }
        (Segment::Index(i), Value::Seq(items)) => {
            let len = items.len();
            let item = items
                .get_mut(*i)
                .ok_or_else(|| format!("index [{i}] is out of range: the list has {len} items"))?;
            set(item, rest, value, index)
        }
        (Segment::Key(key), _) => Err(format!(
            "cannot set key `{key}`: the value there is not a mapping"
        )),
        (Segment::Index(i), _) => Err(format!(
            "cannot set index [{i}]: the value there is not a list"
        )),
    }
}
