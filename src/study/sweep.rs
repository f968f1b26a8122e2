//! `--sweep KEY=v1,v2,…`: one case value, by its `--set` YAML path, over a list of values at one
//! spacing (issue #8: Δt or CFL number, α, β, solver tolerance, kernel). Each value is checked
//! by loading the case with it (study::run), so a bad key or value is refused before any run.

use crate::config::YamlPath;

/// The ladder's own parameter; a sweep over it is the ladder (`--d0`).
pub const SPACING: &str = "resolution.d0";

/// A parameter and the values it takes, as given (the YAML text of each).
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    pub key: String,
    pub values: Vec<String>,
}

/// Parses `KEY=v1,v2,…`: a `--set` path and at least two distinct scalar values (a flow
/// sequence such as `[1, 2]` cannot be swept: its commas separate values). Numeric values are
/// sorted ascending, others keep their order.
pub fn parse(text: &str) -> Result<Sweep, String> {
    let fail = |why: String| format!("--sweep {text}: {why}");
    let (key, list) = text
        .split_once('=')
        .ok_or_else(|| fail("expected KEY=v1,v2,… (e.g. simulate.alpha=0,0.1,0.5)".into()))?;
    let key = key.trim();
    YamlPath::parse(key).map_err(&fail)?;
    if key == SPACING {
        return Err(fail(format!(
            "{SPACING} is the study's ladder: give the spacings with --d0"
        )));
    }
    let mut values: Vec<String> = Vec::new();
    for v in list.split(',').map(str::trim) {
        if v.is_empty() || v.contains(['/', '\\', '[', ']', '{', '}']) {
            return Err(fail(format!(
                "{key}: expected scalar values separated by commas, got {v:?}"
            )));
        }
        if !values.iter().any(|u| u == v) {
            values.push(v.to_owned());
        }
    }
    if values.len() < 2 {
        return Err(fail(format!(
            "{key}: a sweep needs at least two distinct values, got {values:?}"
        )));
    }
    let mut sweep = Sweep {
        key: key.to_owned(),
        values,
    };
    if let Some(x) = sweep.numeric() {
        let mut pairs: Vec<(f64, String)> = x.into_iter().zip(sweep.values).collect();
        pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
        sweep.values = pairs.into_iter().map(|p| p.1).collect();
    }
    Ok(sweep)
}

impl Sweep {
    /// The values as numbers, when every one is a finite number.
    pub fn numeric(&self) -> Option<Vec<f64>> {
        self.values
            .iter()
            .map(|v| v.parse::<f64>().ok().filter(|x| x.is_finite()))
            .collect()
    }

    /// The `--set` text of one value.
    pub fn assignment(&self, value: &str) -> String {
        format!("{}={value}", self.key)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numeric_values_are_sorted_and_deduplicated_others_keep_their_order() {
        let s = parse("simulate.time_step.cfl=0.5, 0.125,0.25,0.5").unwrap();
        assert_eq!(s.key, "simulate.time_step.cfl");
        assert_eq!(s.values, ["0.125", "0.25", "0.5"]);
        assert_eq!(s.numeric().unwrap(), [0.125, 0.25, 0.5]);
        let k = parse("resolution.kernel=wendland_c2,cubic_spline").unwrap();
        assert_eq!(k.values, ["wendland_c2", "cubic_spline"]);
        assert!(k.numeric().is_none());
    }

    #[test]
    fn malformed_sweeps_name_what_is_wrong() {
        for (text, expect) in [
            ("simulate.alpha", "expected KEY=v1,v2"),
            ("simulate.alpha=0.1", "at least two distinct values"),
            ("simulate.alpha=0.1,0.1", "at least two distinct values"),
            ("simulate.alpha=0.1,,0.2", "expected scalar values"),
            ("walls[0].tank.min=[0,0],[1,1]", "expected scalar values"),
            ("simulate..alpha=0,1", "empty key"),
            ("resolution.d0=0.04,0.02", "give the spacings with --d0"),
        ] {
            let e = parse(text).unwrap_err();
            assert!(
                e.starts_with(&format!("--sweep {text}")) && e.contains(expect),
                "{text}: {e}"
            );
        }
    }
}
