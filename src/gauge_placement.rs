//! `washout check`'s test of where the gauges are: a probe point inside a solid reads nothing
//! the user meant. A level gauge reads the water column from its point up
//! (`water_level::column_top`), so one more than a d₀ under a floor's face reads its own point
//! for the whole run; a velocity or pressure gauge in a solid reads the kernel-weighted fluid
//! around it, which lies on one side only. Tested on the solids' signed distance (geometry::
//! sdf), which also covers points deeper than the wall particles' shell and thin plates.

use crate::config::model::{Case, GaugeKind};
use crate::geometry::Solids;
use crate::Vector;

/// One warning per gauge whose point lies inside a solid of the case (its signed distance
/// below zero, the solids as set up at t = 0). Wall-pressure gauges are meant to sit on a face
/// and are not tested.
pub fn warnings<const D: usize>(case: &Case) -> Vec<String> {
    let d0 = case.resolution.d0;
    let solids = Solids::<D>::from_config(&case.walls, &case.bodies);
    let mut out = Vec::new();
    for (i, g) in case.output.gauges.iter().enumerate() {
        if g.kind == GaugeKind::WallPressure {
            continue;
        }
        let at = Vector::<D>::from_iterator(g.at.iter().copied());
        let Some((s, _, solid)) = solids.distance(&at) else {
            continue;
        };
        let depth = -s;
        if depth <= 1e-9 * d0 {
            continue;
        }
        let consequence = match g.kind {
            GaugeKind::Level if depth > d0 => {
                "a level gauge reads the water column from its point up, so this one reads its \
                 own point (a dry bed) for the whole run: put the point on the face"
            }
            GaugeKind::Level => "put the point on the face",
            _ => {
                "it reads the fluid within a kernel support of a point in the solid, from one \
                 side only: move the point into the water"
            }
        };
        out.push(format!(
            "output.gauges[{i}] ({}): the point {:?} lies {depth:.4} m inside walls[{solid}] ({}); \
             {consequence}",
            g.name, g.at, case.wall_names[solid]
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 2D tank (floor at z = 0) with a 0.1 m box standing in it, and one gauge.
    fn case_with(at: [f64; 2], kind: &str) -> Case {
        let text = format!(
            "version: 1\ncase: t\ndimension: 2\nfluid: {{regions: [{{min: [0, 0], max: [0.4, 0.5]}}]}}\n\
             walls: [{{tank: {{min: [0, 0], max: [1, 1], open_top: true}}}}, \
             {{name: block, box: {{min: [0.6, 0], max: [0.7, 0.1]}}}}]\n\
             domain: {{min: [-0.1, -0.1], max: [1.1, 1.1]}}\nresolution: {{d0: 0.02}}\n\
             simulate: {{end_time: 0.1}}\n\
             output: {{gauges: [{{name: g, kind: {kind}, at: [{}, {}]}}]}}\n",
            at[0], at[1]
        );
        crate::config::load_case_text(&text, std::path::Path::new("t.yaml"), &[])
            .expect("a valid case")
    }

    #[test]
    fn a_level_gauge_on_the_face_passes_and_one_under_it_is_named() {
        assert!(warnings::<2>(&case_with([0.2, 0.0], "level")).is_empty());
        let shallow = warnings::<2>(&case_with([0.2, -0.005], "level"));
        assert_eq!(shallow.len(), 1);
        assert!(
            shallow[0].contains("0.0050 m inside walls[0] (wall0)"),
            "{}",
            shallow[0]
        );
        assert!(!shallow[0].contains("dry bed"), "{}", shallow[0]);
        // Deeper than the wall particles' shell (3 layers of 0.02 m): still named.
        let deep = warnings::<2>(&case_with([0.2, -0.25], "level"));
        assert!(deep[0].contains("output.gauges[0] (g)"), "{}", deep[0]);
        assert!(deep[0].contains("0.2500 m inside"), "{}", deep[0]);
        assert!(deep[0].contains("dry bed"), "{}", deep[0]);
    }

    #[test]
    fn velocity_gauges_in_water_pass_and_in_a_solid_are_named() {
        assert!(warnings::<2>(&case_with([0.2, 0.026], "velocity")).is_empty());
        // Just outside the block's face, in the water: no warning.
        assert!(warnings::<2>(&case_with([0.595, 0.05], "velocity")).is_empty());
        let msg = warnings::<2>(&case_with([0.62, 0.05], "velocity"));
        assert!(
            msg[0].contains("0.0200 m inside walls[1] (block)"),
            "{}",
            msg[0]
        );
        assert!(
            msg[0].contains("move the point into the water"),
            "{}",
            msg[0]
        );
        assert!(warnings::<2>(&case_with([0.2, -0.03], "wall_pressure")).is_empty());
    }
}
