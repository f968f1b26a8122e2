//! Small CSV tables of text cells (summary tables with names and units beside numbers). Cells
//! are written as given and must not contain commas, quotes or line breaks; numbers are
//! formatted by the caller ([`number`] for the round-trip form).

/// A table as CSV text: the header line, then one line per row.
///
/// # Panics
/// If a cell contains a comma, a double quote or a line break, or a row is not as wide as the
/// header.
pub fn text_csv<S: AsRef<str>>(header: &[&str], rows: &[Vec<S>]) -> String {
    let mut s = header.join(",");
    s.push('\n');
    for row in rows {
        assert_eq!(row.len(), header.len(), "CSV row width");
        let cells: Vec<&str> = row.iter().map(|c| c.as_ref()).collect();
        for c in &cells {
            assert!(!c.contains([',', '"', '\n', '\r']), "bad CSV cell {c:?}");
        }
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    s
}

/// The round-trip form of a number, as in [`super::CsvTable`] (`inf` for +∞).
pub fn number(x: f64) -> String {
    format!("{x:?}")
}

/// Parse text CSV: the header and the rows of trimmed cells, each as wide as the header.
/// Lines starting with `#` and blank lines are skipped; the error names the line.
pub fn parse_text_csv(text: &str) -> Result<(Vec<String>, Vec<Vec<String>>), String> {
    super::csv::parse_cells(text, "cells", |c| Ok(c.to_owned()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_errors() {
        let text = text_csv(&["a", "b"], &[vec!["x".to_string(), number(0.1)]]);
        assert_eq!(text, "a,b\nx,0.1\n");
        let (h, r) = parse_text_csv(&text).unwrap();
        assert_eq!(h, ["a", "b"]);
        assert_eq!(r, [["x", "0.1"]]);
        assert_eq!(number(f64::INFINITY), "inf");
        assert!(parse_text_csv("a,b\n1\n")
            .unwrap_err()
            .starts_with("line 2"));
    }
}
