//! The simulate stage's `forces.csv` as force histories per body.
//!
//! Per-body layout: `t`, then for each body b `b_Fx, b_Fz, b_My` (3D: `b_Fx, b_Fy, b_Fz,
//! b_Mx, b_My, b_Mz`), then its parts `b_Fx_p …` (pressure), `b_Fx_v …` (viscous), `b_Fx_s …`
//! (surface integral). Bodies are found from their `<b>_Fx` columns; the parts are not read.
//! The older layout, `walls_fx_pressure, walls_fz_pressure, walls_fx_viscous, …` (one body,
//! `walls`, no moment), is read as body `walls` with each component the sum of its parts.

use super::forces::column_values;
use super::PostError;

/// The components a body may have, in the order they are listed.
pub const COMPONENTS: [&str; 6] = ["Fx", "Fy", "Fz", "Mx", "My", "Mz"];

/// One body's force and moment histories.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyForces {
    pub name: String,
    /// (component, values) in the order of [`COMPONENTS`], only those in the table.
    pub components: Vec<(String, Vec<f64>)>,
}

impl BodyForces {
    pub fn get(&self, component: &str) -> Option<&[f64]> {
        self.components
            .iter()
            .find(|(c, _)| c == component)
            .map(|(_, v)| v.as_slice())
    }
}

/// The time column and every body.
#[derive(Debug, Clone, PartialEq)]
pub struct ForceTable {
    pub t: Vec<f64>,
    pub bodies: Vec<BodyForces>,
}

const LEGACY_SUFFIX: &str = "_fx_pressure";

/// The bodies of a parsed forces table, in column order.
pub fn force_table(header: &[String], rows: &[Vec<f64>]) -> Result<ForceTable, PostError> {
    let t = column_values(header, rows, "t")?;
    let per_body: Vec<&str> = header
        .iter()
        .filter_map(|h| h.strip_suffix("_Fx"))
        .collect();
    let bodies = if per_body.is_empty() {
        legacy_bodies(header, rows)?
    } else {
        per_body
            .iter()
            .map(|&b| {
                let components = COMPONENTS
                    .iter()
                    .filter(|c| header.iter().any(|h| *h == format!("{b}_{c}")))
                    .map(|c| {
                        Ok((
                            c.to_string(),
                            column_values(header, rows, &format!("{b}_{c}"))?,
                        ))
                    })
                    .collect::<Result<Vec<_>, PostError>>()?;
                Ok(BodyForces {
                    name: b.to_owned(),
                    components,
                })
            })
            .collect::<Result<Vec<_>, PostError>>()?
    };
    if bodies.is_empty() {
        return Err(PostError::NoColumn {
            column: "<body>_Fx".into(),
            columns: header.join(", "),
        });
    }
    Ok(ForceTable { t, bodies })
}

/// Bodies of the older layout, `<b>_f{x,y,z}_{pressure,viscous}`.
fn legacy_bodies(header: &[String], rows: &[Vec<f64>]) -> Result<Vec<BodyForces>, PostError> {
    header
        .iter()
        .filter_map(|h| h.strip_suffix(LEGACY_SUFFIX))
        .map(|b| {
            let components = ["x", "y", "z"]
                .iter()
                .filter(|a| header.iter().any(|h| *h == format!("{b}_f{a}_pressure")))
                .map(|a| {
                    let values = column_values(header, rows, &format!("{b}_f{a}"))?;
                    Ok((format!("F{a}"), values))
                })
                .collect::<Result<Vec<_>, PostError>>()?;
            Ok(BodyForces {
                name: b.to_owned(),
                components,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::parse_csv;

    fn table(text: &str) -> Result<ForceTable, PostError> {
        let (h, r) = parse_csv(text).unwrap();
        force_table(&h, &r)
    }

    #[test]
    fn bodies_of_the_per_body_layout() {
        let text = "t,girder_Fx,girder_Fz,girder_My,tank_Fx,tank_Fz,tank_My,\
girder_Fx_p,girder_Fz_p,girder_My_p,tank_Fx_p,tank_Fz_p,tank_My_p\n\
0,1,2,3,4,5,6,7,8,9,10,11,12\n0.1,1.5,2.5,3.5,4.5,5.5,6.5,7,8,9,10,11,12\n";
        let f = table(text).unwrap();
        assert_eq!(f.t, vec![0.0, 0.1]);
        let names: Vec<&str> = f.bodies.iter().map(|b| b.name.as_str()).collect();
        assert_eq!(names, ["girder", "tank"]);
        let g = &f.bodies[0];
        let comps: Vec<&str> = g.components.iter().map(|(c, _)| c.as_str()).collect();
        assert_eq!(comps, ["Fx", "Fz", "My"]);
        assert_eq!(g.get("My"), Some(&[3.0, 3.5][..]));
        assert_eq!(f.bodies[1].get("Fx"), Some(&[4.0, 4.5][..]));
        assert_eq!(g.get("Fy"), None);
    }

    #[test]
    fn the_older_layout_sums_its_parts() {
        let text = "t,walls_fx_pressure,walls_fz_pressure,walls_fx_viscous,walls_fz_viscous\n\
0,1,2,0.5,0.25\n1,3,4,0.5,0.25\n";
        let f = table(text).unwrap();
        assert_eq!(f.bodies.len(), 1);
        assert_eq!(f.bodies[0].name, "walls");
        assert_eq!(f.bodies[0].get("Fx"), Some(&[1.5, 3.5][..]));
        assert_eq!(f.bodies[0].get("Fz"), Some(&[2.25, 4.25][..]));
        let e = table("t,a,b\n0,1,2\n").unwrap_err();
        assert!(e.to_string().contains("<body>_Fx"), "{e}");
    }
}
