//! bodies.csv (issue 6): per moving body `b` (its wall name), its centre of mass `b_x, b_z`
//! (3D: `b_y` too), orientation (2D: `b_angle`, rad about y, positive turning +z towards +x;
//! 3D: `b_roll, b_pitch, b_yaw`, the x–y–z Euler angles of nalgebra's `euler_angles`),
//! velocity `b_vx …`, angular velocity `b_wy` (3D: `b_wx, b_wy, b_wz`), the fluid's force
//! `b_Fx …` and, per support `s`, its reaction `b_s_Fx …` (summed over the contact points of
//! a `ground`) and `b_s_holds` (1 while it carries load, 0 when free or broken).

use crate::config::model::{BodySupportKind, Case};
use crate::coupling::{body_order, outline};
use crate::simulation::Simulation;

fn axes(dim: usize) -> &'static [&'static str] {
    if dim == 2 {
        &["x", "z"]
    } else {
        &["x", "y", "z"]
    }
}

/// Per moving body of the case, in the order of `State::bodies` (coupling::body_order): its
/// name and, per support, (name, how many rigid supports it made: the outline's vertices for a
/// `ground`, else 1). Empty without moving bodies.
pub type BodyLayout = Vec<(String, Vec<(String, usize)>)>;

/// The layout of bodies.csv, made once per run (`Outputs::new`).
pub fn body_layout(case: &Case) -> BodyLayout {
    let (force, pms) = body_order(case);
    force
        .into_iter()
        .chain(pms)
        .map(|i| {
            let b = case.bodies[i].as_ref().expect("body_order lists bodies");
            let supports = b
                .supports
                .iter()
                .map(|s| {
                    let count = match s.kind {
                        BodySupportKind::Ground { .. } => match case.dimension {
                            2 => outline::<2>(&case.walls[i]).len(),
                            _ => outline::<3>(&case.walls[i]).len(),
                        },
                        _ => 1,
                    };
                    (s.name.clone(), count)
                })
                .collect();
            (case.wall_names[i].clone(), supports)
        })
        .collect()
}

pub fn body_columns(dim: usize, layout: &BodyLayout) -> Vec<String> {
    let ax = axes(dim);
    let angles: &[&str] = if dim == 2 {
        &["angle"]
    } else {
        &["roll", "pitch", "yaw"]
    };
    let spins: &[&str] = if dim == 2 { &["y"] } else { &["x", "y", "z"] };
    let mut cols = vec!["t".to_string()];
    for (b, supports) in layout {
        cols.extend(ax.iter().map(|a| format!("{b}_{a}")));
        cols.extend(angles.iter().map(|a| format!("{b}_{a}")));
        cols.extend(ax.iter().map(|a| format!("{b}_v{a}")));
        cols.extend(spins.iter().map(|a| format!("{b}_w{a}")));
        cols.extend(ax.iter().map(|a| format!("{b}_F{a}")));
        for (s, _) in supports {
            cols.extend(ax.iter().map(|a| format!("{b}_{s}_F{a}")));
            cols.push(format!("{b}_{s}_holds"));
        }
    }
    cols
}

pub fn body_row<const D: usize>(layout: &BodyLayout, sim: &Simulation<D>) -> Vec<f64> {
    let mut row = vec![sim.state.time];
    for (k, (_, supports)) in layout.iter().enumerate() {
        let s = &sim.state.bodies[k];
        let b = &s.body;
        row.extend(b.position.iter());
        if D == 2 {
            row.push(b.angle());
        } else {
            let (r, p, y) = b.orientation.euler_angles();
            row.extend([r, p, y]);
        }
        row.extend(b.velocity.iter());
        let w = b.angular_velocity();
        if D == 2 {
            row.push(w.y);
        } else {
            row.extend(w.iter());
        }
        match sim.loads.get(k) {
            Some(l) => row.extend(l.total().iter()),
            None => row.extend(std::iter::repeat_n(0.0, D)),
        }
        let mut first = 0;
        for (_, count) in supports {
            let group = &s.supports[first..first + *count];
            first += *count;
            let mut f = crate::Vector::<D>::zeros();
            for x in group {
                f += x.force;
            }
            row.extend(f.iter());
            row.push(f64::from(u8::from(group.iter().any(|x| x.loaded()))));
        }
    }
    row
}
