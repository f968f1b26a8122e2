//! STL import (stl_io 0.11: binary or ASCII, f32) into an indexed triangle mesh, and small
//! binary/ASCII writers for the geometry generator and the tests.
//!
//! stl_io merges vertices by their f32 bit pattern, which keeps −0.0 and +0.0 apart and so
//! opens a mesh along such a seam; we merge ourselves with −0.0 folded into +0.0. A binary
//! file is recognised by its size (84 + 50 n bytes for the n triangles of its header), so a
//! binary file whose header starts with `solid` is read as binary, and a truncated binary file
//! is reported as such instead of as an ASCII syntax error.

use super::MeshError;
use std::collections::HashMap;
use std::io::{Cursor, Write};
use std::path::Path;

/// Triangles over shared vertices, in the file's units.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RawMesh {
    pub vertices: Vec<[f64; 3]>,
    pub faces: Vec<[u32; 3]>,
}

/// Reads an STL file (binary or ASCII) and merges identical vertices.
pub fn read(path: &Path) -> Result<RawMesh, MeshError> {
    let bytes =
        std::fs::read(path).map_err(|e| MeshError::new(path, format!("cannot read: {e}")))?;
    parse(&bytes).map_err(|m| MeshError::new(path, m))
}

/// Parses STL bytes; the error says what is wrong with the file.
pub fn parse(bytes: &[u8]) -> Result<RawMesh, String> {
    if bytes.is_empty() {
        return Err("empty file: expected an STL mesh (binary or ASCII)".into());
    }
    let binary_count = (bytes.len() >= 84)
        .then(|| u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as u64);
    let is_binary = binary_count.is_some_and(|n| 84 + 50 * n == bytes.len() as u64);
    let looks_ascii = bytes.trim_ascii_start().starts_with(b"solid");
    if !is_binary && !looks_ascii {
        return Err(match binary_count {
            Some(n) => format!(
                "truncated or corrupt binary STL: the header announces {n} triangles \
                 ({} bytes), the file has {} bytes",
                84 + 50 * n,
                bytes.len()
            ),
            None => format!(
                "not an STL file: {} bytes, shorter than a binary header (84 bytes) and not \
                 ASCII (`solid ...`)",
                bytes.len()
            ),
        });
    }
    let mut cursor = Cursor::new(bytes);
    let kind = if is_binary { "binary" } else { "ASCII" };
    let reader = stl_io::create_stl_reader(&mut cursor)
        .map_err(|e| format!("cannot parse {kind} STL: {e}"))?;
    let mut mesh = RawMesh::default();
    let mut index: HashMap<[u32; 3], u32> = HashMap::new();
    for (t, triangle) in reader.enumerate() {
        let triangle =
            triangle.map_err(|e| format!("cannot parse {kind} STL at triangle {t}: {e}"))?;
        let mut face = [0u32; 3];
        for (k, v) in triangle.vertices.iter().enumerate() {
            let key = v.0.map(|c| (c + 0.0).to_bits());
            let next = mesh.vertices.len() as u32;
            face[k] = *index.entry(key).or_insert_with(|| {
                mesh.vertices.push(v.0.map(f64::from));
                next
            });
        }
        mesh.faces.push(face);
    }
    if mesh.faces.is_empty() {
        return Err(format!(
            "{kind} STL without triangles: expected a closed mesh"
        ));
    }
    Ok(mesh)
}

impl RawMesh {
    /// (b − a) × (c − a) of a face abc: twice its area along its right-hand normal.
    pub fn face_cross(&self, f: &[u32; 3]) -> [f64; 3] {
        let [a, b, c] = f.map(|i| self.vertices[i as usize]);
        let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ]
    }

    /// |(b − a) × (c − a)|: twice the face's area.
    pub fn twice_area(&self, f: &[u32; 3]) -> f64 {
        let n = self.face_cross(f);
        (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt()
    }
}

fn unit_normal(mesh: &RawMesh, f: &[u32; 3]) -> [f32; 3] {
    let l = mesh.twice_area(f).max(f64::MIN_POSITIVE);
    mesh.face_cross(f).map(|c| (c / l) as f32)
}

/// Binary STL bytes of a mesh (coordinates rounded to f32, as the format stores them).
pub fn to_binary(mesh: &RawMesh) -> Vec<u8> {
    let mut out = Vec::with_capacity(84 + 50 * mesh.faces.len());
    let mut header = [b' '; 80];
    header[..15].copy_from_slice(b"washout binary ");
    out.extend_from_slice(&header);
    out.extend_from_slice(&(mesh.faces.len() as u32).to_le_bytes());
    for f in &mesh.faces {
        for c in unit_normal(mesh, f) {
            out.extend_from_slice(&c.to_le_bytes());
        }
        for &i in f {
            for c in mesh.vertices[i as usize] {
                out.extend_from_slice(&(c as f32).to_le_bytes());
            }
        }
        out.extend_from_slice(&[0, 0]);
    }
    out
}

/// ASCII STL text of a mesh; f32 values are printed so that they read back bit for bit.
pub fn to_ascii(mesh: &RawMesh, name: &str) -> Vec<u8> {
    let mut out = Vec::new();
    let _ = writeln!(out, "solid {name}");
    for f in &mesh.faces {
        let n = unit_normal(mesh, f);
        let _ = writeln!(out, "  facet normal {:e} {:e} {:e}", n[0], n[1], n[2]);
        let _ = writeln!(out, "    outer loop");
        for &i in f {
            let v = mesh.vertices[i as usize].map(|c| c as f32);
            let _ = writeln!(out, "      vertex {:e} {:e} {:e}", v[0], v[1], v[2]);
        }
        let _ = writeln!(out, "    endloop");
        let _ = writeln!(out, "  endfacet");
    }
    let _ = writeln!(out, "endsolid {name}");
    out
}
