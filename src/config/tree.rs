//! A YAML document as a small tree that remembers where each node came from, built from the
//! parser's events. Overrides edit this tree; the deserialiser and the validator read it.

use super::path::{Segment, YamlPath};
use serde_saphyr::granit_parser::{Event, Parser, ScalarStyle, Span};
use std::collections::HashMap;

/// Where a node came from: a line of the file (1-based) or the n-th `--set` override.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Origin {
    Line(usize),
    Override(usize),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Node {
    pub value: Value,
    pub origin: Origin,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A scalar's text; `plain` is false for quoted and block scalars (always strings).
    Scalar {
        text: String,
        plain: bool,
    },
    Seq(Vec<Node>),
    Map(Vec<Entry>),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    pub key: String,
    pub key_origin: Origin,
    pub value: Node,
}

/// A YAML syntax error: the parser's message and the line (1-based) where known.
#[derive(Debug, Clone, PartialEq)]
pub struct SyntaxError {
    pub line: Option<usize>,
    pub message: String,
}

impl Node {
    pub fn null(origin: Origin) -> Self {
        let value = Value::Scalar {
            text: String::new(),
            plain: true,
        };
        Self { value, origin }
    }

    /// Levels of sequences and mappings in this tree (0 for a scalar).
    pub fn depth(&self) -> usize {
        match &self.value {
            Value::Scalar { .. } => 0,
            Value::Seq(items) => 1 + items.iter().map(Node::depth).max().unwrap_or(0),
            Value::Map(entries) => 1 + entries.iter().map(|e| e.value.depth()).max().unwrap_or(0),
        }
    }

    /// The number of nodes in this tree.
    pub fn count(&self) -> usize {
        1 + match &self.value {
            Value::Scalar { .. } => 0,
            Value::Seq(items) => items.iter().map(Node::count).sum(),
            Value::Map(entries) => entries.iter().map(|e| e.value.count()).sum(),
        }
    }

    /// Marks this node and everything below it as coming from override `index`.
    pub fn mark_override(&mut self, index: usize) {
        self.origin = Origin::Override(index);
        match &mut self.value {
            Value::Scalar { .. } => {}
            Value::Seq(items) => items.iter_mut().for_each(|item| item.mark_override(index)),
            Value::Map(entries) => entries.iter_mut().for_each(|entry| {
                entry.key_origin = Origin::Override(index);
                entry.value.mark_override(index);
            }),
        }
    }

    /// The origin to blame for `path`: the line of its key (or of the item), the override
    /// that set its value, or that of the deepest existing ancestor when `path` is absent.
    pub fn locate(&self, path: &YamlPath) -> Origin {
        let mut node = self;
        let mut origin = self.origin;
        for segment in &path.0 {
            let next = match (segment, &node.value) {
                (Segment::Key(key), Value::Map(entries)) => {
                    entries.iter().find(|entry| &entry.key == key).map(|entry| {
                        let blame = match entry.value.origin {
                            Origin::Override(i) => Origin::Override(i),
                            Origin::Line(_) => entry.key_origin,
                        };
                        (&entry.value, blame)
                    })
                }
                (Segment::Index(index), Value::Seq(items)) => {
                    items.get(*index).map(|item| (item, item.origin))
                }
                _ => None,
            };
            match next {
                Some((child, blame)) => {
                    node = child;
                    origin = blame;
                }
                None => break,
            }
        }
        origin
    }
}

/// Parses one YAML document; an empty document is a null scalar.
pub fn parse(text: &str) -> Result<Node, SyntaxError> {
    let mut builder = Builder::default();
    for item in Parser::new_from_str(text) {
        let (event, span) = item.map_err(|e| SyntaxError {
            line: Some(e.marker().line()),
            message: format!("{} (column {})", e.info(), e.marker().col() + 1),
        })?;
        builder.event(event, span)?;
    }
    Ok(builder.root.unwrap_or_else(|| Node::null(Origin::Line(1))))
}

/// Largest number of nodes a document may expand to (aliases counted at every use), so that a
/// few lines of nested aliases cannot exhaust memory.
pub const MAX_NODES: usize = 100_000;
/// Deepest nesting of sequences and mappings (deeper trees would exhaust the stack).
pub const MAX_DEPTH: usize = 64;

enum Frame {
    Seq(Vec<Node>),
    Map(Vec<Entry>, Option<(String, Origin)>),
}

#[derive(Default)]
struct Builder {
    stack: Vec<(Frame, Origin, usize)>,
    anchors: HashMap<usize, Node>,
    root: Option<Node>,
    documents: usize,
    nodes: usize,
}

impl Builder {
    fn event(&mut self, event: Event<'_>, span: Span) -> Result<(), SyntaxError> {
        let origin = Origin::Line(span.start.line());
        let too = |message: String| SyntaxError {
            line: Some(span.start.line()),
            message,
        };
        let below = match &event {
            Event::Alias(id) => self.anchors.get(id).map_or(0, Node::depth),
            _ => 0,
        };
        if self.stack.len() + below > MAX_DEPTH {
            return Err(too(format!(
                "expected at most {MAX_DEPTH} levels of nesting"
            )));
        }
        self.nodes += match &event {
            Event::Alias(id) => self.anchors.get(id).map_or(1, Node::count),
            _ => 1,
        };
        if self.nodes > MAX_NODES {
            return Err(too(format!(
                "expected at most {MAX_NODES} values (aliases counted at every use)"
            )));
        }
        match event {
            Event::DocumentStart(..) => {
                self.documents += 1;
                if self.documents > 1 {
                    return Err(SyntaxError {
                        line: Some(span.start.line()),
                        message: "expected a single YAML document, found another".into(),
                    });
                }
            }
            Event::Scalar(text, style, anchor, _) => {
                let plain = style == ScalarStyle::Plain;
                let value = Value::Scalar {
                    text: text.into_owned(),
                    plain,
                };
                self.complete(Node { value, origin }, anchor)?;
            }
            Event::SequenceStart(_, anchor, _) => {
                self.stack.push((Frame::Seq(vec![]), origin, anchor))
            }
            Event::MappingStart(_, anchor, _) => {
                self.stack.push((Frame::Map(vec![], None), origin, anchor))
            }
            Event::SequenceEnd | Event::MappingEnd => {
                if let Some((frame, origin, anchor)) = self.stack.pop() {
                    let value = match frame {
                        Frame::Seq(items) => Value::Seq(items),
                        Frame::Map(entries, _) => Value::Map(entries),
                    };
                    self.complete(Node { value, origin }, anchor)?;
                }
            }
            Event::Alias(id) => {
                let node = self.anchors.get(&id).cloned().ok_or_else(|| SyntaxError {
                    line: Some(span.start.line()),
                    message: "alias to an unknown anchor".into(),
                })?;
                self.complete(node, 0)?;
            }
            _ => {}
        }
        Ok(())
    }

    fn complete(&mut self, node: Node, anchor: usize) -> Result<(), SyntaxError> {
        if anchor != 0 {
            self.anchors.insert(anchor, node.clone());
        }
        let Some((frame, _, _)) = self.stack.last_mut() else {
            self.root = Some(node);
            return Ok(());
        };
        match frame {
            Frame::Seq(items) => items.push(node),
            Frame::Map(entries, pending) => match pending.take() {
                Some((key, key_origin)) => entries.push(Entry {
                    key,
                    key_origin,
                    value: node,
                }),
                None => {
                    let line = match node.origin {
                        Origin::Line(line) => Some(line),
                        Origin::Override(_) => None,
                    };
                    let Value::Scalar { text, .. } = node.value else {
                        return Err(SyntaxError {
                            line,
                            message: "mapping keys must be plain names".into(),
                        });
                    };
                    if entries.iter().any(|entry| entry.key == text) {
                        return Err(SyntaxError {
                            line,
                            message: format!("duplicate key `{text}`"),
                        });
                    }
                    *pending = Some((text, node.origin));
                }
            },
        }
        Ok(())
    }
}
