//! A serde deserialiser over the YAML [`Node`] tree that knows the path of every value, so
//! type errors, unknown keys and missing keys name the YAML path they occur at.

use super::path::YamlPath;
use super::scalar::{resolve, Resolved};
use super::tree::{Node, Value};
use serde::de::{self, value::StringDeserializer, IntoDeserializer, Visitor};
use std::fmt;

/// A deserialisation error at a YAML path.
#[derive(Debug, Clone, PartialEq)]
pub struct DeError {
    pub path: Option<YamlPath>,
    /// Set by `missing_field`: the key that is absent below `path`.
    missing: Option<String>,
    pub message: String,
}

impl DeError {
    fn new(path: &YamlPath, message: String) -> Self {
        Self {
            path: Some(path.clone()),
            missing: None,
            message,
        }
    }

    /// Attaches `path` unless a deeper path is already known.
    fn at(mut self, path: &YamlPath) -> Self {
        if self.path.is_none() {
            self.path = Some(match self.missing.take() {
                Some(key) => path.key(&key),
                None => path.clone(),
            });
        }
        self
    }
}

impl fmt::Display for DeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for DeError {}

impl de::Error for DeError {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        Self {
            path: None,
            missing: None,
            message: msg.to_string(),
        }
    }

    fn unknown_field(_field: &str, expected: &'static [&'static str]) -> Self {
        Self::custom(format!(
            "unknown key; expected one of: {}",
            expected.join(", ")
        ))
    }

    fn unknown_variant(variant: &str, expected: &'static [&'static str]) -> Self {
        Self::custom(format!(
            "expected one of: {}; got \"{variant}\"",
            expected.join(", ")
        ))
    }

    fn missing_field(field: &'static str) -> Self {
        Self {
            path: None,
            missing: Some(field.to_owned()),
            message: "missing required key".into(),
        }
    }
}

/// Deserialises `T` from the whole tree.
pub fn from_node<T: de::DeserializeOwned>(node: &Node) -> Result<T, DeError> {
    let root = YamlPath::root();
    T::deserialize(NodeDe {
        node,
        path: root.clone(),
    })
    .map_err(|e| e.at(&root))
}

/// How a node is quoted in messages: `"high"`, `1.5`, `a list`.
pub fn describe(node: &Node) -> String {
    match &node.value {
        Value::Scalar { text, plain } => match resolve(text, *plain) {
            Resolved::Null => "nothing (null)".into(),
            Resolved::Str(s) => format!("\"{s}\""),
            _ => text.clone(),
        },
        Value::Seq(_) => "a list".into(),
        Value::Map(_) => "a mapping".into(),
    }
}

struct NodeDe<'a> {
    node: &'a Node,
    path: YamlPath,
}

impl NodeDe<'_> {
    fn expected(&self, what: &str) -> DeError {
        DeError::new(
            &self.path,
            format!("expected {what}, got {}", describe(self.node)),
        )
    }

    fn is_null(&self) -> bool {
        matches!(&self.node.value, Value::Scalar { text, plain } if resolve(text, *plain) == Resolved::Null)
    }
}

impl<'de> de::Deserializer<'de> for NodeDe<'_> {
    type Error = DeError;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        match &self.node.value {
            Value::Scalar { text, plain } => match resolve(text, *plain) {
                Resolved::Null => visitor.visit_unit(),
                Resolved::Bool(b) => visitor.visit_bool(b),
                Resolved::Int(i) => visitor.visit_i64(i),
                Resolved::Float(x) => visitor.visit_f64(x),
                Resolved::Str(s) => visitor.visit_str(s),
            },
            Value::Seq(items) => visitor.visit_seq(SeqDe {
                items: items.iter().enumerate(),
                path: &self.path,
            }),
            Value::Map(entries) => visitor.visit_map(MapDe {
                entries,
                next: 0,
                path: &self.path,
            }),
        }
    }

    fn deserialize_bool<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        match &self.node.value {
            Value::Scalar { text, plain } => match resolve(text, *plain) {
                Resolved::Bool(b) => visitor.visit_bool(b),
                _ => Err(self.expected("true or false")),
            },
            _ => Err(self.expected("true or false")),
        }
    }

    fn deserialize_str<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        match &self.node.value {
            Value::Scalar { text, .. } => visitor.visit_str(text),
            _ => Err(self.expected("a text value")),
        }
    }

    fn deserialize_string<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_str(visitor)
    }

    fn deserialize_identifier<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_str(visitor)
    }

    fn deserialize_option<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        if self.is_null() {
            visitor.visit_none()
        } else {
            visitor.visit_some(self)
        }
    }

    fn deserialize_seq<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        match &self.node.value {
            Value::Seq(_) => self.deserialize_any(visitor),
            _ => Err(self.expected("a list")),
        }
    }

    fn deserialize_map<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        match &self.node.value {
            Value::Map(_) => self.deserialize_any(visitor),
            _ if self.is_null() => visitor.visit_map(MapDe {
                entries: &[],
                next: 0,
                path: &self.path,
            }),
            _ => Err(self.expected("a mapping")),
        }
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        _fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, DeError> {
        self.deserialize_map(visitor)
    }

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        _name: &'static str,
        variants: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, DeError> {
        match &self.node.value {
            Value::Scalar { text, .. } => {
                let name: StringDeserializer<DeError> = text.clone().into_deserializer();
                visitor.visit_enum(name).map_err(|e| e.at(&self.path))
            }
            _ => Err(self.expected(&format!("one of: {}", variants.join(", ")))),
        }
    }

    fn deserialize_ignored_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        visitor.visit_unit()
    }

    serde::forward_to_deserialize_any! {
        i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char bytes byte_buf
        unit unit_struct newtype_struct tuple tuple_struct
    }
}

struct SeqDe<'a, I> {
    items: I,
    path: &'a YamlPath,
}

impl<'de, 'a, I: Iterator<Item = (usize, &'a Node)>> de::SeqAccess<'de> for SeqDe<'a, I> {
    type Error = DeError;

    fn next_element_seed<T: de::DeserializeSeed<'de>>(
        &mut self,
        seed: T,
    ) -> Result<Option<T::Value>, DeError> {
        let Some((index, node)) = self.items.next() else {
            return Ok(None);
        };
        let path = self.path.index(index);
        let de = NodeDe {
            node,
            path: path.clone(),
        };
        seed.deserialize(de).map(Some).map_err(|e| e.at(&path))
    }
}

struct MapDe<'a> {
    entries: &'a [super::tree::Entry],
    next: usize,
    path: &'a YamlPath,
}

impl<'de> de::MapAccess<'de> for MapDe<'_> {
    type Error = DeError;

    fn next_key_seed<K: de::DeserializeSeed<'de>>(
        &mut self,
        seed: K,
    ) -> Result<Option<K::Value>, DeError> {
        let Some(entry) = self.entries.get(self.next) else {
            return Ok(None);
        };
        let key: StringDeserializer<DeError> = entry.key.clone().into_deserializer();
        seed.deserialize(key)
            .map(Some)
            .map_err(|e| e.at(&self.path.key(&entry.key)))
    }

    fn next_value_seed<V: de::DeserializeSeed<'de>>(
        &mut self,
        seed: V,
    ) -> Result<V::Value, DeError> {
        let entry = &self.entries[self.next];
        self.next += 1;
        let path = self.path.key(&entry.key);
        let de = NodeDe {
            node: &entry.value,
            path: path.clone(),
        };
        seed.deserialize(de).map_err(|e| e.at(&path))
    }
}
