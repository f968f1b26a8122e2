//! Resolution advice for mesh solids (DESIGN §3): particles across the thinnest part and
//! across the girder height, with warnings below 3 and 10. The thinnest part is the shortest
//! inward-normal chord from a face (segment) centre to the opposite surface: exact for webs,
//! flanges and slabs with right-angled corners, and conservative (shorter than the part) next
//! to acute corners, e.g. 0.034 m for the 0.05 m high trapezoid model with its 68° corners.

use crate::config::model::{Case, Solid};

/// Fewer particles than this across the thinnest part is warned about.
pub const MIN_ACROSS_THINNEST: f64 = 3.0;
/// Fewer particles than this across the girder height is warned about.
pub const MIN_ACROSS_HEIGHT: f64 = 10.0;

/// Per mesh solid: (walls index, thinnest part [m], height [m]).
pub fn sizes(case: &Case) -> Vec<(usize, f64, f64)> {
    case.walls
        .iter()
        .enumerate()
        .filter_map(|(k, w)| match w {
            Solid::Mesh(m) => Some(match (&m.geometry.section, case.dimension) {
                (Some(section), 2) => {
                    let (lo, hi) = section.bounds();
                    (k, section.thinnest(), hi[1] - lo[1])
                }
                _ => (
                    k,
                    m.geometry.solid.thinnest(),
                    m.geometry.solid.hi[2] - m.geometry.solid.lo[2],
                ),
            }),
            _ => None,
        })
        .collect()
}

/// Lines of advice and the warnings among them.
pub fn advice(case: &Case) -> (Vec<String>, Vec<String>) {
    let d0 = case.resolution.d0;
    let mut lines = Vec::new();
    let mut warnings = Vec::new();
    for (k, thin, height) in sizes(case) {
        let (a, b) = (thin / d0, height / d0);
        lines.push(format!(
            "walls[{k}]: {a:.1} particles across the thinnest part ({thin:.4} m), {b:.1} across \
             the height ({height:.4} m)"
        ));
        if a < MIN_ACROSS_THINNEST {
            warnings.push(format!(
                "walls[{k}]: only {a:.1} particles across the thinnest part ({thin:.4} m); below \
                 {MIN_ACROSS_THINNEST} the part is not resolved: reduce resolution.d0 below {:.4} m",
                thin / MIN_ACROSS_THINNEST
            ));
        }
        if b < MIN_ACROSS_HEIGHT {
            warnings.push(format!(
                "walls[{k}]: only {b:.1} particles across the girder height ({height:.4} m); \
                 below {MIN_ACROSS_HEIGHT} forces are poorly resolved: reduce resolution.d0 \
                 below {:.4} m",
                height / MIN_ACROSS_HEIGHT
            ));
        }
    }
    for w in &case.walls {
        if let Solid::Mesh(m) = w {
            warnings.extend(
                m.geometry
                    .solid
                    .warnings
                    .iter()
                    .map(|s| format!("{}: {s}", m.geometry.file.display())),
            );
        }
    }
    (lines, warnings)
}
