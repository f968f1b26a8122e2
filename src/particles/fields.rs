//! The field registry: a particle set lists its output fields once, and every writer (VTU,
//! checkpoints later) takes them from here, so adding a field is one line.

use crate::Vector;

/// One named per-point field, flattened: `components` values per point (1 or 3).
#[derive(Debug, Clone, PartialEq)]
pub struct Field {
    pub name: String,
    pub components: usize,
    pub values: Vec<f64>,
}

impl Field {
    pub fn scalar(name: &str, v: &[f64]) -> Self {
        Field {
            name: name.into(),
            components: 1,
            values: v.to_vec(),
        }
    }

    pub fn vector<const D: usize>(name: &str, v: &[Vector<D>]) -> Self {
        Field {
            name: name.into(),
            components: 3,
            values: v.iter().flat_map(to_xyz).collect(),
        }
    }

    pub fn flag(name: &str, v: &[bool]) -> Self {
        Field {
            name: name.into(),
            components: 1,
            values: v.iter().map(|&b| if b { 1.0 } else { 0.0 }).collect(),
        }
    }

    pub fn ids(name: &str, v: &[u32]) -> Self {
        Field {
            name: name.into(),
            components: 1,
            values: v.iter().map(|&b| b as f64).collect(),
        }
    }
}

/// Points with their fields, ready for a writer. Points are always 3D: a 2D case lives in the
/// x–z plane, so (x, z) maps to (x, 0, z).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PointCloud {
    pub points: Vec<[f64; 3]>,
    pub fields: Vec<Field>,
}

/// Map a D-dimensional vector to x, y, z: 2D (x, z) → (x, 0, z).
pub fn to_xyz<const D: usize>(v: &Vector<D>) -> [f64; 3] {
    match D {
        2 => [v[0], 0.0, v[1]],
        3 => [v[0], v[1], v[2]],
        _ => panic!("dimension must be 2 or 3"),
    }
}
