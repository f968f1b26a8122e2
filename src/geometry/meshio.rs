//! Non-STL meshes through Python meshio (cargo feature `meshio`, pyo3): the file's points and
//! its triangle cells (quads split into two triangles), merged into one surface.

use super::stl::RawMesh;
use super::MeshError;
use pyo3::prelude::*;
use std::path::Path;

fn from_python(py: Python<'_>, path: &Path) -> PyResult<Result<RawMesh, String>> {
    let meshio = py.import("meshio")?;
    let mesh = meshio.call_method1("read", (path.to_string_lossy().into_owned(),))?;
    let points: Vec<Vec<f64>> = mesh.getattr("points")?.call_method0("tolist")?.extract()?;
    let mut out = RawMesh::default();
    for p in &points {
        match p.as_slice() {
            [x, y, z] => out.vertices.push([*x, *y, *z]),
            [x, y] => out.vertices.push([*x, *y, 0.0]),
            _ => return Ok(Err(format!("a point with {} coordinates", p.len()))),
        }
    }
    for block in mesh.getattr("cells")?.try_iter()? {
        let block = block?;
        let kind: String = block.getattr("type")?.extract()?;
        let cells: Vec<Vec<i64>> = block.getattr("data")?.call_method0("tolist")?.extract()?;
        let index = |c: &[i64]| -> Option<Vec<u32>> {
            c.iter()
                .map(|&i| {
                    u32::try_from(i)
                        .ok()
                        .filter(|&i| (i as usize) < points.len())
                })
                .collect()
        };
        for c in &cells {
            let Some(c) = index(c) else {
                return Ok(Err(format!(
                    "a {kind} cell with a vertex index out of range"
                )));
            };
            match kind.as_str() {
                "triangle" => out.faces.push([c[0], c[1], c[2]]),
                "quad" => out.faces.extend([[c[0], c[1], c[2]], [c[0], c[2], c[3]]]),
                "vertex" | "line" => {}
                other => {
                    return Ok(Err(format!(
                        "`{other}` cells: expected a surface of triangles or quads"
                    )))
                }
            }
        }
    }
    if out.faces.is_empty() {
        return Ok(Err(
            "no triangle or quad cells: expected a closed surface".into()
        ));
    }
    Ok(Ok(out))
}

pub fn read(path: &Path) -> Result<RawMesh, MeshError> {
    Python::attach(|py| match from_python(py, path) {
        Ok(Ok(mesh)) => Ok(mesh),
        Ok(Err(message)) => Err(MeshError::new(path, message)),
        Err(e) => Err(MeshError::new(path, format!("meshio cannot read it: {e}"))),
    })
}
