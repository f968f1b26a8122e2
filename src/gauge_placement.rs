//! `washout check`'s test of where the gauges are: a probe point inside a solid reads nothing
//! the user meant. A level gauge reads the water column from its point up
//! (`water_level::column_top`), so one more than a d₀ under a floor's face reads its own point
//! for the whole run; a velocity or pressure gauge in a solid reads the kernel-weighted fluid
//! around it, which lies on one side only.

use crate::config::model::{Case, GaugeKind};
use crate::particles::WallSet;
use crate::Vector;

/// One warning per gauge whose point lies behind a solid's surface: in the cell (the cube
/// of side d₀) of a wall particle, on the solid's side of that particle's face. Wall-pressure
/// gauges are meant to sit on a face and are not tested; ghosts lie in the water.
pub fn warnings<const D: usize>(case: &Case, walls: &WallSet<D>, d0: f64) -> Vec<String> {
    let mut out = Vec::new();
    for (i, g) in case.output.gauges.iter().enumerate() {
        if g.kind == GaugeKind::WallPressure {
            continue;
        }
        let at = Vector::<D>::from_iterator(g.at.iter().copied());
        let Some((k, depth)) = depth_inside(walls, &at, d0) else {
            continue;
        };
        let solid = usize::from(walls.solid[k]);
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

/// The deepest a point lies behind the face of a wall particle whose cell holds it, with that
/// particle: None when no cell holds the point or it is on the water's side of every face.
fn depth_inside<const D: usize>(
    walls: &WallSet<D>,
    at: &Vector<D>,
    d0: f64,
) -> Option<(usize, f64)> {
    let half = 0.5 * d0 * (1.0 + 1e-9);
    (0..walls.len())
        .filter(|&k| !walls.ghost[k])
        .filter_map(|k| {
            let r = at - walls.pos[k];
            if r.amax() > half {
                return None;
            }
            let depth = walls.dist[k] - r.dot(&walls.normal[k]);
            (depth > 1e-9 * d0).then_some((k, depth))
        })
        .max_by(|a, b| a.1.total_cmp(&b.1).then(b.0.cmp(&a.0)))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A floor of wall particles at z = −d₀/2, −3d₀/2, … under x ∈ [0, 1] (2D).
    fn floor(d0: f64) -> WallSet<2> {
        let mut w = WallSet::<2>::default();
        for layer in 0..3 {
            for c in 0..(1.0 / d0) as usize {
                let z = -(layer as f64 + 0.5) * d0;
                w.push(
                    Vector::<2>::new((c as f64 + 0.5) * d0, z),
                    Vector::<2>::new(0.0, 1.0),
                    -z,
                    0,
                );
            }
        }
        w
    }

    fn case_with(at: [f64; 2], kind: &str) -> Case {
        let text = format!(
            "version: 1\ncase: t\ndimension: 2\nfluid: {{regions: [{{min: [0, 0], max: [1, 0.5]}}]}}\n\
             walls: [{{tank: {{min: [0, 0], max: [1, 1], open_top: true}}}}]\n\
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
        let d0 = 0.02;
        let w = floor(d0);
        let on = case_with([0.51, 0.0], "level");
        assert!(warnings(&on, &w, d0).is_empty());
        let shallow = case_with([0.51, -0.005], "level");
        let msg = warnings(&shallow, &w, d0);
        assert_eq!(msg.len(), 1);
        assert!(
            msg[0].contains("0.0050 m inside walls[0] (wall0)"),
            "{}",
            msg[0]
        );
        assert!(!msg[0].contains("dry bed"), "{}", msg[0]);
        let deep = case_with([0.51, -0.05], "level");
        let msg = warnings(&deep, &w, d0);
        assert!(msg[0].contains("output.gauges[0] (g)"), "{}", msg[0]);
        assert!(msg[0].contains("0.0500 m inside"), "{}", msg[0]);
        assert!(msg[0].contains("dry bed"), "{}", msg[0]);
    }

    #[test]
    fn velocity_gauges_in_water_pass_and_in_a_wall_are_named() {
        let d0 = 0.02;
        let w = floor(d0);
        assert!(warnings(&case_with([0.5, 0.026], "velocity"), &w, d0).is_empty());
        let msg = warnings(&case_with([0.5, -0.03], "velocity"), &w, d0);
        assert!(
            msg[0].contains("move the point into the water"),
            "{}",
            msg[0]
        );
        assert!(warnings(&case_with([0.5, -0.03], "wall_pressure"), &w, d0).is_empty());
    }
}
