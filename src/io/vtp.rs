//! VTK XML PolyData (`.vtp`) of a triangle surface, ASCII: the girder surface ParaView shows
//! with the particles, with the outward face normals as cell data.

use super::atomic::{write_atomic, IoError};
use crate::geometry::stl::RawMesh;
use std::fmt::Write;
use std::path::Path;

fn join<T: std::fmt::Display>(items: impl Iterator<Item = T>) -> String {
    let mut s = String::new();
    for (i, v) in items.enumerate() {
        if i > 0 {
            s.push(' ');
        }
        let _ = write!(s, "{v}");
    }
    s
}

/// The XML text of a surface.
pub fn to_vtp(mesh: &RawMesh) -> String {
    let (np, nf) = (mesh.vertices.len(), mesh.faces.len());
    let normals = mesh.faces.iter().flat_map(|f| {
        let n = mesh.face_cross(f);
        let l = mesh.twice_area(f).max(f64::MIN_POSITIVE);
        n.map(|c| c / l)
    });
    let array = |name: &str, kind: &str, comps: usize, data: String| {
        let comps = if comps > 1 {
            format!(" NumberOfComponents=\"{comps}\"")
        } else {
            String::new()
        };
        format!("<DataArray type=\"{kind}\" Name=\"{name}\"{comps} format=\"ascii\">{data}</DataArray>\n")
    };
    let mut x = String::from("<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n");
    let _ = writeln!(x, "<Piece NumberOfPoints=\"{np}\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"{nf}\">");
    x.push_str("<CellData Normals=\"normal\">\n");
    x.push_str(&array("normal", "Float64", 3, join(normals)));
    x.push_str("</CellData>\n<Points>\n");
    x.push_str(&array(
        "Points",
        "Float64",
        3,
        join(mesh.vertices.iter().flatten()),
    ));
    x.push_str("</Points>\n<Polys>\n");
    x.push_str(&array(
        "connectivity",
        "Int64",
        1,
        join(mesh.faces.iter().flatten()),
    ));
    x.push_str(&array("offsets", "Int64", 1, join((1..=nf).map(|i| 3 * i))));
    x.push_str("</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n");
    x
}

/// Writes the surface to `path` atomically.
pub fn write_vtp(path: &Path, mesh: &RawMesh) -> Result<(), IoError> {
    write_atomic(path, to_vtp(mesh).as_bytes())
}
