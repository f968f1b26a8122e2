//! Resolution of plain scalars by the YAML 1.2 core schema (null, booleans, numbers).

/// What a scalar means.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Resolved<'a> {
    Null,
    Bool(bool),
    Int(i64),
    Float(f64),
    Str(&'a str),
}

/// Resolves a scalar; quoted and block scalars (`plain == false`) are always strings.
pub fn resolve(text: &str, plain: bool) -> Resolved<'_> {
    if !plain {
        return Resolved::Str(text);
    }
    match text {
        "" | "~" | "null" | "Null" | "NULL" => return Resolved::Null,
        "true" | "True" | "TRUE" => return Resolved::Bool(true),
        "false" | "False" | "FALSE" => return Resolved::Bool(false),
        ".nan" | ".NaN" | ".NAN" => return Resolved::Float(f64::NAN),
        _ => {}
    }
    let (sign, magnitude) = match text.strip_prefix('-') {
        Some(rest) => (-1.0, rest),
        None => (1.0, text.strip_prefix('+').unwrap_or(text)),
    };
    if matches!(magnitude, ".inf" | ".Inf" | ".INF") {
        return Resolved::Float(sign * f64::INFINITY);
    }
    if let Some(value) = integer(text, magnitude, sign) {
        return Resolved::Int(value);
    }
    if is_decimal(magnitude) {
        if let Ok(value) = magnitude.parse::<f64>() {
            return Resolved::Float(sign * value);
        }
    }
    Resolved::Str(text)
}

fn integer(text: &str, magnitude: &str, sign: f64) -> Option<i64> {
    if let Some(hex) = text.strip_prefix("0x") {
        return i64::from_str_radix(hex, 16).ok();
    }
    if let Some(octal) = text.strip_prefix("0o") {
        return i64::from_str_radix(octal, 8).ok();
    }
    if !magnitude.is_empty() && magnitude.bytes().all(|b| b.is_ascii_digit()) {
        let value = magnitude.parse::<i64>().ok()?;
        return Some(if sign < 0.0 { -value } else { value });
    }
    None
}

/// `( \. [0-9]+ | [0-9]+ ( \. [0-9]* )? ) ( [eE] [-+]? [0-9]+ )?`
fn is_decimal(text: &str) -> bool {
    let (mantissa, exponent) = match text.find(['e', 'E']) {
        Some(at) => (&text[..at], Some(&text[at + 1..])),
        None => (text, None),
    };
    let (whole, fraction) = match mantissa.split_once('.') {
        Some((whole, fraction)) => (whole, Some(fraction)),
        None => (mantissa, None),
    };
    let digits = |s: &str| s.bytes().all(|b| b.is_ascii_digit());
    let mantissa_ok = match fraction {
        Some(fraction) => {
            digits(whole) && digits(fraction) && !(whole.is_empty() && fraction.is_empty())
        }
        None => !whole.is_empty() && digits(whole),
    };
    let exponent_ok = exponent.is_none_or(|e| {
        let e = e.strip_prefix(['+', '-']).unwrap_or(e);
        !e.is_empty() && digits(e)
    });
    mantissa_ok && exponent_ok
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn core_schema() {
        assert_eq!(resolve("~", true), Resolved::Null);
        assert_eq!(resolve("true", true), Resolved::Bool(true));
        assert_eq!(resolve("-12", true), Resolved::Int(-12));
        assert_eq!(resolve("0x1f", true), Resolved::Int(31));
        assert_eq!(resolve("1.0e-6", true), Resolved::Float(1.0e-6));
        assert_eq!(resolve(".5", true), Resolved::Float(0.5));
        assert_eq!(resolve("-.inf", true), Resolved::Float(f64::NEG_INFINITY));
        assert!(matches!(resolve(".nan", true), Resolved::Float(x) if x.is_nan()));
        assert_eq!(resolve("inf", true), Resolved::Str("inf"));
        assert_eq!(resolve("2 cm", true), Resolved::Str("2 cm"));
        assert_eq!(resolve("1.", true), Resolved::Float(1.0));
        assert_eq!(resolve("1e", true), Resolved::Str("1e"));
        assert_eq!(resolve("12", false), Resolved::Str("12"));
    }
}
