//! ParaView collection files (`.pvd`): a time series of `.vtu` files, rewritten whole, atomically,
//! after each output so that ParaView can open a run while it is still going.

use std::fmt::Write as _;
use std::path::Path;

use super::atomic::{write_atomic, IoError};

/// A time series of data files, in push order: `(time, file name relative to the .pvd)`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PvdCollection {
    /// The `(time, relative file name)` entries, in push order.
    pub entries: Vec<(f64, String)>,
}

impl PvdCollection {
    /// An empty collection.
    pub fn new() -> Self {
        Self::default()
    }

    /// Append the file `file` (relative to the `.pvd`) at simulation time `time`.
    pub fn push(&mut self, time: f64, file: impl Into<String>) {
        self.entries.push((time, file.into()));
    }

    /// The collection as XML. Times are printed so that they parse back to the same f64.
    pub fn to_xml(&self) -> String {
        let mut s = String::from(
            "<?xml version=\"1.0\"?>\n\
             <VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n\
             <Collection>\n",
        );
        for (t, file) in &self.entries {
            let _ = writeln!(
                s,
                "<DataSet timestep=\"{t:?}\" group=\"\" part=\"0\" file=\"{}\"/>",
                escape(file)
            );
        }
        s.push_str("</Collection>\n</VTKFile>\n");
        s
    }

    /// Write the whole collection to `path`, atomically.
    pub fn write(&self, path: &Path) -> Result<(), IoError> {
        write_atomic(path, self.to_xml().as_bytes())
    }
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn unescape(s: &str) -> String {
    s.replace("&quot;", "\"")
        .replace("&apos;", "'")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&")
}

/// Read the `(timestep, file)` entries of a `.pvd` file, in file order. A simple parser for the
/// files [`PvdCollection::write`] makes: one `<DataSet .../>` element per entry, attributes in
/// double quotes.
pub fn read_pvd(path: &Path) -> Result<Vec<(f64, String)>, IoError> {
    let parse_err = |message: String| IoError::Parse {
        path: path.to_path_buf(),
        message,
    };
    let text = std::fs::read_to_string(path).map_err(|source| IoError::Read {
        path: path.to_path_buf(),
        source,
    })?;
    if !text.contains("type=\"Collection\"") {
        return Err(parse_err("not a VTK Collection file".into()));
    }
    let mut entries = Vec::new();
    for (i, chunk) in text.split("<DataSet").skip(1).enumerate() {
        let element = chunk.split('>').next().unwrap_or_default();
        let attr = |name: &str| {
            attribute(element, name)
                .ok_or_else(|| parse_err(format!("DataSet {} has no {name} attribute", i + 1)))
        };
        let t_text = attr("timestep")?;
        let t = t_text
            .parse::<f64>()
            .map_err(|e| parse_err(format!("DataSet {}: timestep {t_text:?}: {e}", i + 1)))?;
        entries.push((t, unescape(attr("file")?)));
    }
    Ok(entries)
}

fn attribute<'a>(element: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = element.find(&key)? + key.len();
    let len = element[start..].find('"')?;
    Some(&element[start..start + len])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::test_dir::TestDir;

    #[test]
    fn round_trip_three_entries() {
        let dir = TestDir::new("pvd");
        let path = dir.path().join("fluid.pvd");
        let mut pvd = PvdCollection::new();
        pvd.push(0.0, "fluid_000000.vtu");
        pvd.write(&path).unwrap();
        pvd.push(0.1 + 0.2, "fluid_000001.vtu");
        pvd.push(1.0e-7 / 3.0, "odd & \"name\".vtu");
        pvd.write(&path).unwrap();
        let back = read_pvd(&path).unwrap();
        assert_eq!(back.len(), 3);
        for ((t, f), (u, g)) in pvd.entries.iter().zip(&back) {
            assert_eq!(t.to_bits(), u.to_bits());
            assert_eq!(f, g);
        }
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(text.contains(
            r#"<DataSet timestep="0.30000000000000004" group="" part="0" file="fluid_000001.vtu"/>"#
        ));
    }

    #[test]
    fn rejects_non_collection() {
        let dir = TestDir::new("pvd_bad");
        let path = dir.path().join("x.pvd");
        std::fs::write(&path, "<VTKFile type=\"UnstructuredGrid\"/>").unwrap();
        assert!(matches!(read_pvd(&path), Err(IoError::Parse { .. })));
    }
}
