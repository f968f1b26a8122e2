//! Faces of tanks and boxes off the case lattice (DESIGN §3): every face of a box, and a
//! tank's faces beside the water. Lattice points sit at
//! origin + (i + ½) d₀, so a face at origin + i d₀ lies half a spacing from the particles on
//! both sides. A face elsewhere leaves the fluid closer to it than d₀/2 and the wall's first
//! layer further than d₀/2 inside; a face on a row of lattice points makes that row walls at
//! d₀/4 from a face taken d₀/4 in front of them (voxelize::in_solid): a 0.61 m tank at
//! d₀ = 0.02 (30.5 d₀) moves one side wall d₀/4 into the water (before 2026-12-17 the row was
//! water, which leaked through it).

use crate::config::model::{Case, Solid};
use crate::geometry::Shape;
use crate::Vector;

/// How far (in d₀) from a lattice face a face may lie before it is reported.
const TOLERANCE: f64 = 1.0e-6;

/// Whether the face of the box `min`–`max` at `x` on axis `k` lies within d₀ of a fluid
/// region (its box grown by d₀), where the lattice puts water beside it.
fn touches_water(case: &Case, min: &[f64], max: &[f64], k: usize, x: f64) -> bool {
    let d0 = case.resolution.d0;
    case.fluid.regions.iter().any(|r| {
        (0..min.len()).all(|a| {
            let (lo, hi) = (r.min[a] - d0, r.max[a] + d0);
            if a == k {
                lo <= x && x <= hi
            } else {
                min[a] < hi && max[a] > lo
            }
        })
    })
}

/// Whether the centre of the face at `x` on axis `k` of wall `w`'s box lies where no water
/// can reach it: inside another wall (a column's foot in the floor) or outside the domain
/// (a bed carried on beyond a periodic side).
fn out_of_reach<const D: usize>(
    case: &Case,
    w: usize,
    min: &[f64],
    max: &[f64],
    k: usize,
    x: f64,
) -> bool {
    let mut centre = Vector::<D>::from_iterator((0..D).map(|a| 0.5 * (min[a] + max[a])));
    centre[k] = x;
    let outside =
        (0..D).any(|a| centre[a] <= case.domain.min[a] || centre[a] >= case.domain.max[a]);
    outside
        || case
            .walls
            .iter()
            .enumerate()
            .any(|(v, solid)| v != w && Shape::<D>::from_config(solid).distance(&centre).0 <= 0.0)
}

/// One warning per face of a box, or of a tank beside the water, that is not on the lattice.
pub fn warnings<const D: usize>(case: &Case) -> Vec<String> {
    let d0 = case.resolution.d0;
    let origin = crate::scenario::lattice::<D>(case).origin;
    let axes = ["x", "y", "z"];
    let axis_name = |k: usize| {
        if case.dimension == 2 && k == 1 {
            "z"
        } else {
            axes[k]
        }
    };
    let mut out = Vec::new();
    for (w, solid) in case.walls.iter().enumerate() {
        let (kind, min, max, open_top) = match solid {
            Solid::Tank { min, max, open_top } => ("tank", min, max, *open_top),
            Solid::Box { min, max } => ("box", min, max, false),
            _ => continue,
        };
        for (bound, face) in [("min", min), ("max", max)] {
            for (k, &x) in face.iter().enumerate() {
                // An open tank has no face at its top.
                if open_top && bound == "max" && k + 1 == face.len() {
                    continue;
                }
                // A box stands in the flow, and water reaches every face of it in time (Yeh &
                // Petroff's column, dry at the start); a tank's faces away from the water stay dry.
                if kind == "tank" && !touches_water(case, min, max, k, x) {
                    continue;
                }
                if kind == "box" && out_of_reach::<D>(case, w, min, max, k, x) {
                    continue;
                }
                let cells = (x - origin[k]) / d0;
                if (cells - cells.round()).abs() > TOLERANCE {
                    out.push(format!(
                        "walls[{w}].{kind}.{bound}[{k}] ({} = {x} m) is {cells:.3} d0 from the lattice origin, not a whole number: the nearest lattice points are {:.3} d0 from it instead of 0.5 (the wall stands off its face, fluid against it can leak through it, and a box's surface integral, the forces.csv `_s` columns, is not evaluated); make the distances multiples of d0 = {d0} m",
                        axis_name(k),
                        (cells - cells.floor() - 0.5).abs(),
                    ));
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn case(tank_max_x: &str, box_top: &str) -> Case {
        let text = format!(
            "version: 1\ncase: t\ndimension: 2\nfluid:\n  regions:\n    - {{ min: [0.0, 0.0], max: [0.5, 0.3] }}\n\
             walls:\n  - tank: {{ min: [0.0, 0.0], max: [{tank_max_x}, 0.53], open_top: true }}\n\
             \x20 - box: {{ min: [0.5, 0.0], max: [0.6, {box_top}] }}\n\
             domain: {{ min: [-0.1, -0.1], max: [1.2, 0.7] }}\nresolution:\n  d0: 0.02\nsimulate:\n  end_time: 1.0\n"
        );
        crate::config::load_case_text(&text, Path::new("t.yaml"), &[]).unwrap()
    }

    #[test]
    fn a_face_beside_the_water_off_the_lattice_is_warned_about() {
        // Aligned, but for the open top (0.53 m, 26.5 d0), which has no face.
        assert!(warnings::<2>(&case("1.0", "0.46")).is_empty());
        // The tank's far wall 50.5 d0 out, beside the water's d0-grown region only through
        // the other axes — it is 0.51 m beyond the region, so not either.
        assert!(warnings::<2>(&case("1.01", "0.46")).is_empty());
        // A box's top off the lattice above the water (0.45 m, 22.5 d0): the water can reach it.
        let w = warnings::<2>(&case("1.0", "0.45"));
        assert_eq!(w.len(), 1, "{w:?}");
        assert!(
            w[0].starts_with("walls[1].box.max[1] (z = 0.45 m) is 22.500 d0"),
            "{w:?}"
        );
        // The box's top 10.5 d0 up, inside the water's height.
        let w = warnings::<2>(&case("1.0", "0.21"));
        assert_eq!(w.len(), 1, "{w:?}");
        assert!(
            w[0].starts_with("walls[1].box.max[1] (z = 0.21 m) is 10.500 d0"),
            "{w:?}"
        );
    }
}
