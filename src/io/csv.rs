//! Small CSV tables of f64 (force histories, probes, diagnostics), rewritten whole, atomically.

use std::fmt::Write as _;
use std::path::Path;

use super::atomic::{write_atomic, IoError};

/// A table with a header line and rows of f64, all as wide as the header.
///
/// Numbers are written with Rust's shortest round-trip form (`{:?}`: `0.1`, `3.0`, `1e-12`), so
/// a value read back with `str::parse::<f64>` is bitwise the one written, and tiny or huge
/// values stay short.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CsvTable {
    header: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl CsvTable {
    /// An empty table with these column names.
    ///
    /// # Panics
    /// If a name is empty or contains a comma, a double quote or a line break.
    pub fn new<S: AsRef<str>>(header: &[S]) -> Self {
        let header: Vec<String> = header.iter().map(|s| s.as_ref().to_owned()).collect();
        for name in &header {
            assert!(
                !name.is_empty() && !name.contains([',', '"', '\n', '\r']),
                "bad CSV column name {name:?}"
            );
        }
        CsvTable {
            header,
            rows: Vec::new(),
        }
    }

    /// The column names.
    pub fn header(&self) -> &[String] {
        &self.header
    }

    /// The rows pushed so far.
    pub fn rows(&self) -> &[Vec<f64>] {
        &self.rows
    }

    /// Append a row.
    ///
    /// # Panics
    /// If `row` is not as long as the header.
    pub fn push_row(&mut self, row: &[f64]) {
        assert_eq!(
            row.len(),
            self.header.len(),
            "CSV row has {} values for {} columns",
            row.len(),
            self.header.len()
        );
        self.rows.push(row.to_vec());
    }

    /// The table as CSV text: the header line, then one line per row.
    pub fn to_csv(&self) -> String {
        let mut s = self.header.join(",");
        s.push('\n');
        for row in &self.rows {
            for (i, x) in row.iter().enumerate() {
                let sep = if i == 0 { "" } else { "," };
                let _ = write!(s, "{sep}{x:?}");
            }
            s.push('\n');
        }
        s
    }

    /// Write the whole table to `path`, atomically.
    pub fn write(&self, path: &Path) -> Result<(), IoError> {
        write_atomic(path, self.to_csv().as_bytes())
    }
}

/// Read a CSV file of f64 columns: returns the header and the rows (see [`parse_csv`]).
pub fn read_csv(path: &Path) -> Result<(Vec<String>, Vec<Vec<f64>>), IoError> {
    let text = std::fs::read_to_string(path).map_err(|source| IoError::Read {
        path: path.to_path_buf(),
        source,
    })?;
    parse_csv(&text).map_err(|message| IoError::Parse {
        path: path.to_path_buf(),
        message,
    })
}

/// Parse CSV text of f64 columns: returns the header and the rows. Blank lines and lines
/// starting with `#` are skipped; every row must be as wide as the header. The error names the
/// line.
pub fn parse_csv(text: &str) -> Result<(Vec<String>, Vec<Vec<f64>>), String> {
    parse_cells(text, "values", |s| {
        s.parse::<f64>().map_err(|e| e.to_string())
    })
}

/// Parse CSV text with `cell` turning each trimmed cell into a value (`what` names them in
/// the width error); see [`parse_csv`].
pub fn parse_cells<T>(
    text: &str,
    what: &str,
    cell: impl Fn(&str) -> Result<T, String>,
) -> Result<(Vec<String>, Vec<Vec<T>>), String> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.starts_with('#'));
    let header: Vec<String> = match lines.next() {
        Some((_, l)) => l.split(',').map(|s| s.trim().to_owned()).collect(),
        None => return Err("no header line".into()),
    };
    let mut rows = Vec::new();
    for (i, line) in lines {
        let row = line
            .split(',')
            .map(|s| cell(s.trim()))
            .collect::<Result<Vec<T>, _>>()
            .map_err(|e| format!("line {}: {e}", i + 1))?;
        if row.len() != header.len() {
            return Err(format!(
                "line {}: {} {what} for {} columns",
                i + 1,
                row.len(),
                header.len()
            ));
        }
        rows.push(row);
    }
    Ok((header, rows))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::test_dir::TestDir;

    #[test]
    fn round_trip() {
        let dir = TestDir::new("csv");
        let path = dir.path().join("forces.csv");
        let mut t = CsvTable::new(&["t", "fx", "fz"]);
        t.push_row(&[0.0, 0.1 + 0.2, -1e-300]);
        t.push_row(&[1.0 / 3.0, f64::MAX, f64::MIN_POSITIVE / 4.0]);
        t.push_row(&[2.0, -0.0, 12345.678]);
        t.write(&path).unwrap();
        let (header, rows) = read_csv(&path).unwrap();
        assert_eq!(header, t.header());
        assert_eq!(rows.len(), 3);
        for (a, b) in rows.iter().zip(t.rows()) {
            let bits = |r: &[f64]| r.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(a), bits(b));
        }
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(
            text.starts_with("t,fx,fz\n0.0,0.30000000000000004,-1e-300\n"),
            "{text}"
        );
    }

    #[test]
    fn skips_comments_and_reports_bad_lines() {
        let dir = TestDir::new("csv_bad");
        let path = dir.path().join("x.csv");
        std::fs::write(&path, "# run 7\na,b\n1,2\n# note\n\n3,x\n").unwrap();
        let err = read_csv(&path).unwrap_err();
        assert!(err.to_string().contains("line 6"), "{err}");
        std::fs::write(&path, "# run 7\na,b\n1,2\n# note\n3,4\n").unwrap();
        let (h, rows) = read_csv(&path).unwrap();
        assert_eq!(h, ["a", "b"]);
        assert_eq!(rows, [[1.0, 2.0], [3.0, 4.0]]);
    }

    #[test]
    #[should_panic(expected = "2 values for 3 columns")]
    fn wrong_row_length_panics() {
        CsvTable::new(&["a", "b", "c"]).push_row(&[1.0, 2.0]);
    }
}
