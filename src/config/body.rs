//! `walls[i].body`: a box or mesh made a rigid body moved by the fluid (issue 6), with its
//! density, initial velocity and supports (bearings, side stoppers, anchors, the ground,
//! contact with fixed walls).

use super::check::{name, real, real_or, vector, Checked, Issue, Range, Unit};
use super::model::{self, BodySupportKind};
use super::path::YamlPath;
use super::raw;

/// The body of wall `solid` at `path` (`walls[i].body`); only boxes and meshes can move.
pub fn body(
    raw: &raw::Body,
    solid: &model::Solid,
    path: &YamlPath,
    dim: usize,
    walls: &Walls,
) -> Checked<model::Body> {
    let default_density = match solid {
        model::Solid::Box { .. } => None,
        model::Solid::Mesh(mesh) => Some(mesh.density),
        _ => {
            return Err(Issue::new(
                path,
                "expected a body on a box or mesh wall only: a tank or plane cannot move",
            ))
        }
    };
    let density_path = path.key("density");
    let density = match (&raw.density, default_density) {
        (Some(d), _) => real(d, &density_path, Range::POSITIVE, Unit::Density)?,
        (None, Some(d)) => d,
        (None, None) => {
            return Err(Issue::new(
                &density_path,
                "expected the body's density in kg/m3 (a box has no default)",
            ))
        }
    };
    let velocity = match &raw.velocity {
        Some(v) => vector(v, &path.key("velocity"), dim, Unit::Speed)?,
        None => vec![0.0; dim],
    };
    let angular_velocity = match &raw.angular_velocity {
        Some(w) => angular_velocity(w, &path.key("angular_velocity"), dim)?,
        None => [0.0; 3],
    };
    let supports = raw
        .supports
        .iter()
        .enumerate()
        .map(|(k, s)| support(s, k, &path.key("supports").index(k), dim, walls))
        .collect::<Checked<Vec<_>>>()?;
    let mut seen = std::collections::HashSet::new();
    for (k, s) in supports.iter().enumerate() {
        if !seen.insert(s.name.clone()) {
            return Err(Issue::new(
                &path.key("supports").index(k).key("name"),
                format!(
                    "expected a unique support name, got \"{}\" a second time",
                    s.name
                ),
            ));
        }
    }
    Ok(model::Body {
        coupling: raw.coupling.unwrap_or_default(),
        density,
        velocity,
        angular_velocity,
        supports,
    })
}

/// (ω_x, ω_y, ω_z) in rad/s; in 2D (the x–z plane) only ω_y, positive turning +z towards +x.
fn angular_velocity(w: &[raw::Num], path: &YamlPath, dim: usize) -> Checked<[f64; 3]> {
    let w = vector(w, path, 3, Unit::AngularSpeed)?;
    if dim == 2 && (w[0] != 0.0 || w[2] != 0.0) {
        return Err(Issue::new(
            path,
            format!(
                "expected [0, ω_y, 0] in a 2D case (the x–z plane turns about y only), got [{}, {}, {}]",
                w[0], w[1], w[2]
            ),
        ));
    }
    Ok([w[0], w[1], w[2]])
}

fn friction(num: &raw::Num, path: &YamlPath) -> Checked<f64> {
    real(num, path, Range::NON_NEGATIVE, Unit::Plain)
}

/// The case's walls, for the names a `contact` support gives.
pub struct Walls<'a> {
    pub names: &'a [String],
    pub solids: &'a [model::Solid],
    /// Whether each wall has a `body` (moves).
    pub moving: &'a [bool],
}

/// The indices of the walls a `contact` support names: fixed boxes and meshes, each once.
fn contact_walls(names: &[String], path: &YamlPath, walls: &Walls) -> Checked<Vec<usize>> {
    if names.is_empty() {
        return Err(Issue::new(
            path,
            "expected the names of the fixed walls the body may touch (boxes or meshes)",
        ));
    }
    let mut with = Vec::new();
    for (k, given) in names.iter().enumerate() {
        let p = path.index(k);
        let Some(i) = walls.names.iter().position(|n| n == given) else {
            return Err(Issue::new(
                &p,
                format!(
                    "expected one of the wall names ({}), got \"{given}\"",
                    walls.names.join(", ")
                ),
            ));
        };
        let fixed_solid = matches!(
            walls.solids[i],
            model::Solid::Box { .. } | model::Solid::Mesh(_)
        );
        if walls.moving[i] || !fixed_solid || with.contains(&i) {
            return Err(Issue::new(
                &p,
                format!(
                    "expected a fixed box or mesh wall, named once, got \"{given}\" ({}); \
                     a tank or plane floor is a `ground` support, a wall a `stopper`",
                    if walls.moving[i] {
                        "a moving body"
                    } else if fixed_solid {
                        "named twice"
                    } else {
                        "a tank or plane"
                    }
                ),
            ));
        }
        with.push(i);
    }
    Ok(with)
}

fn support(
    raw: &raw::BodySupport,
    k: usize,
    path: &YamlPath,
    dim: usize,
    walls: &Walls,
) -> Checked<model::BodySupport> {
    let at = |v: &raw::Vector, p: &YamlPath| vector(v, &p.key("at"), dim, Unit::Metre);
    let kind = match (
        &raw.bearing,
        &raw.stopper,
        &raw.anchor,
        &raw.ground,
        &raw.contact,
    ) {
        (Some(b), None, None, None, None) => {
            let p = path.key("bearing");
            BodySupportKind::Bearing {
                at: at(&b.at, &p)?,
                mu: friction(&b.mu, &p.key("mu"))?,
                seat_half_length: b
                    .seat_half_length
                    .as_ref()
                    .map(|s| real(s, &p.key("seat_half_length"), Range::POSITIVE, Unit::Metre))
                    .transpose()?,
            }
        }
        (None, Some(s), None, None, None) => {
            let p = path.key("stopper");
            let facing = real(&s.facing, &p.key("facing"), Range::ANY, Unit::Plain)?;
            if facing != 1.0 && facing != -1.0 {
                return Err(Issue::new(
                    &p.key("facing"),
                    format!(
                        "expected 1 (the stopper pushes along +x) or -1 (along -x), got {facing}"
                    ),
                ));
            }
            BodySupportKind::Stopper {
                at: at(&s.at, &p)?,
                facing,
                mu: real_or(
                    s.mu.as_ref(),
                    0.0,
                    &p.key("mu"),
                    Range::NON_NEGATIVE,
                    Unit::Plain,
                )?,
            }
        }
        (None, None, Some(a), None, None) => {
            let p = path.key("anchor");
            BodySupportKind::Anchor {
                at: at(&a.at, &p)?,
                capacity: real(
                    &a.capacity,
                    &p.key("capacity"),
                    Range::POSITIVE,
                    Unit::Force,
                )?,
            }
        }
        (None, None, None, Some(g), None) => {
            let p = path.key("ground");
            BodySupportKind::Ground {
                height: real(&g.height, &p.key("height"), Range::ANY, Unit::Metre)?,
                mu: friction(&g.mu, &p.key("mu"))?,
            }
        }
        (None, None, None, None, Some(c)) => {
            let p = path.key("contact");
            BodySupportKind::Contact {
                with: contact_walls(&c.with, &p.key("with"), walls)?,
                mu: friction(&c.mu, &p.key("mu"))?,
            }
        }
        _ => {
            return Err(Issue::new(
                path,
                "expected exactly one of: bearing, stopper, anchor, ground, contact",
            ))
        }
    };
    let name = match &raw.name {
        Some(given) => name(given, &path.key("name"))?,
        None => format!("s{k}"),
    };
    Ok(model::BodySupport { name, kind })
}
