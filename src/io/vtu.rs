//! VTK XML unstructured grids (`.vtu`) of points: one VTK_VERTEX cell per point, one Float64
//! point-data array per field, base64 binary, zlib-compressed. ParaView and VTK 9 read them.

use std::fs::File;
use std::io::{self, BufReader};
use std::path::Path;

use vtkio::model::{
    Attribute, Attributes, ByteOrder, CellType, Cells, DataArray, DataSet, PieceData,
    UnstructuredGridPiece, Version, VertexNumbers, Vtk,
};
use vtkio::xml::Compressor;

use super::atomic::{write_atomic, write_atomic_with, IoError};
use crate::particles::{Field, PointCloud};

/// zlib level for the data arrays: fast, and most of the gain on flags, ids and constant fields.
const ZLIB_LEVEL: u32 = 1;

/// Write `cloud` to `path` as a `.vtu` file, atomically.
///
/// Scalar fields become 1-component arrays, 3-component fields become vector arrays. Fails with
/// [`IoError::Encode`] if a field's length is not `components × points` or `components` is not
/// 1 or 3.
pub fn write_vtu(path: &Path, cloud: &PointCloud) -> Result<(), IoError> {
    let encode_err = |message: String| IoError::Encode {
        path: path.to_path_buf(),
        message,
    };
    let n = cloud.points.len();
    let mut point = Vec::with_capacity(cloud.fields.len());
    for f in &cloud.fields {
        point.push(to_attribute(f, n).map_err(encode_err)?);
    }
    let piece = UnstructuredGridPiece {
        points: cloud
            .points
            .iter()
            .flatten()
            .copied()
            .collect::<Vec<f64>>()
            .into(),
        cells: Cells {
            cell_verts: VertexNumbers::XML {
                connectivity: (0..n as u64).collect(),
                offsets: (1..=n as u64).collect(),
            },
            types: vec![CellType::Vertex; n],
        },
        data: Attributes {
            point,
            cell: Vec::new(),
        },
    };
    let vtk = Vtk {
        version: Version::new_xml(1, 0),
        title: String::new(),
        byte_order: ByteOrder::LittleEndian,
        data: DataSet::inline(piece),
        file_path: None,
    };
    let xml = vtk
        .try_into_xml_format(Compressor::ZLib, ZLIB_LEVEL)
        .map_err(|e| encode_err(e.to_string()))?;
    if n > 0 {
        return write_atomic_with(path, |w| xml.write(w).map_err(to_io_error));
    }
    // vtkio omits the counts of an empty piece, which VTK then refuses to read.
    let mut buf = Vec::new();
    xml.write(&mut buf).map_err(|e| encode_err(e.to_string()))?;
    let text = String::from_utf8_lossy(&buf).replacen("<Piece>", EMPTY_PIECE, 1);
    write_atomic(path, text.as_bytes())
}

const EMPTY_PIECE: &str = r#"<Piece NumberOfPoints="0" NumberOfCells="0">"#;

fn to_attribute(f: &Field, n: usize) -> Result<Attribute, String> {
    let attr = match f.components {
        1 => Attribute::scalars(&f.name, 1),
        3 => Attribute::vectors(&f.name),
        c => return Err(format!("field {:?} has {c} components (1 or 3)", f.name)),
    };
    if f.values.len() != f.components * n {
        return Err(format!(
            "field {:?} has {} values for {n} points × {}",
            f.name,
            f.values.len(),
            f.components
        ));
    }
    Ok(attr.with_data(f.values.clone()))
}

fn to_io_error(e: vtkio::xml::Error) -> io::Error {
    match e {
        vtkio::xml::Error::IO(e) => e,
        e => io::Error::other(e.to_string()),
    }
}

/// Read a `.vtu` file written by [`write_vtu`] (or any single-piece unstructured grid) back into
/// a [`PointCloud`]: points and point-data arrays, converted to f64. Cells are ignored.
pub fn read_vtu(path: &Path) -> Result<PointCloud, IoError> {
    let parse_err = |message: String| IoError::Parse {
        path: path.to_path_buf(),
        message,
    };
    let file = File::open(path).map_err(|source| IoError::Read {
        path: path.to_path_buf(),
        source,
    })?;
    let vtk = Vtk::parse_xml(BufReader::new(file)).map_err(|e| parse_err(e.to_string()))?;
    let piece = UnstructuredGridPiece::from_data_set(vtk.data, path.parent())
        .map_err(|e| parse_err(e.to_string()))?;
    let flat = to_f64(&piece.points).ok_or_else(|| parse_err("points are not numbers".into()))?;
    if flat.len() % 3 != 0 {
        return Err(parse_err(format!("{} point coordinates", flat.len())));
    }
    let points: Vec<[f64; 3]> = flat.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
    let mut fields = Vec::new();
    for attr in piece.data.point {
        if let Attribute::DataArray(DataArray { name, elem, data }) = attr {
            let values =
                to_f64(&data).ok_or_else(|| parse_err(format!("array {name:?} is not numeric")))?;
            let components = elem.num_comp() as usize;
            if values.len() != components * points.len() {
                return Err(parse_err(format!(
                    "array {name:?} has {} values",
                    values.len()
                )));
            }
            fields.push(Field {
                name,
                components,
                values,
            });
        }
    }
    Ok(PointCloud { points, fields })
}

fn to_f64(buf: &vtkio::IOBuffer) -> Option<Vec<f64>> {
    match buf {
        vtkio::IOBuffer::F64(v) => Some(v.clone()),
        other => other.cast_into::<f64>(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::test_dir::TestDir;

    fn assert_bitwise_eq(a: &PointCloud, b: &PointCloud) {
        assert_eq!(a.points.len(), b.points.len());
        for (p, q) in a.points.iter().zip(&b.points) {
            assert_eq!(p.map(f64::to_bits), q.map(f64::to_bits));
        }
        assert_eq!(a.fields.len(), b.fields.len());
        for (f, g) in a.fields.iter().zip(&b.fields) {
            assert_eq!((&f.name, f.components), (&g.name, g.components));
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&f.values), bits(&g.values), "field {}", f.name);
        }
    }

    fn awkward(i: usize) -> f64 {
        [0.1, -0.0, 1e-310, f64::MAX, f64::NAN, 1.0 / 3.0, -7.25][i % 7] * (1.0 + i as f64)
    }

    fn cloud(n: usize, planar: bool) -> PointCloud {
        let points = (0..n)
            .map(|i| {
                let y = if planar { 0.0 } else { awkward(i + 3) };
                [awkward(i) + i as f64 * 0.01, y, -(i as f64).sqrt()]
            })
            .collect();
        let vel: Vec<f64> = (0..3 * n).map(awkward).collect();
        let p: Vec<f64> = (0..n).map(|i| awkward(i + 1) * 1e5).collect();
        let flag: Vec<f64> = (0..n).map(|i| (i % 2) as f64).collect();
        PointCloud {
            points,
            fields: vec![
                Field::scalar("p", &p),
                Field {
                    name: "vel".into(),
                    components: 3,
                    values: vel,
                },
                Field::scalar("free_surface", &flag),
            ],
        }
    }

    fn round_trip(c: &PointCloud, tag: &str) {
        let dir = TestDir::new(tag);
        let path = dir.path().join("fluid_000001.vtu");
        write_vtu(&path, c).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(text.contains(r#"type="UnstructuredGrid""#));
        assert_bitwise_eq(c, &read_vtu(&path).unwrap());
    }

    #[test]
    fn round_trip_planar_cloud() {
        round_trip(&cloud(257, true), "vtu2d");
    }

    #[test]
    fn round_trip_3d_cloud() {
        round_trip(&cloud(1000, false), "vtu3d");
    }

    #[test]
    fn round_trip_whole_compression_blocks() {
        round_trip(&cloud(4096, false), "vtu4096");
    }

    #[test]
    fn round_trip_empty_cloud_keeps_counts() {
        let mut c = cloud(0, false);
        round_trip(&c, "vtu0");
        c.fields.clear();
        let dir = TestDir::new("vtu0b");
        let path = dir.path().join("empty.vtu");
        write_vtu(&path, &c).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(text.contains(EMPTY_PIECE), "{text}");
        assert_eq!(read_vtu(&path).unwrap(), c);
    }

    #[test]
    fn round_trip_single_point_without_fields() {
        let c = PointCloud {
            points: vec![[1.0, 2.0, 3.0]],
            fields: vec![],
        };
        round_trip(&c, "vtu1");
    }

    #[test]
    fn rejects_inconsistent_field() {
        let dir = TestDir::new("vtu_bad");
        let path = dir.path().join("bad.vtu");
        let mut c = cloud(4, true);
        c.fields[0].values.pop();
        let err = write_vtu(&path, &c).unwrap_err();
        assert!(matches!(err, IoError::Encode { .. }), "{err}");
        assert!(err.to_string().contains("\"p\""), "{err}");
        assert!(!path.exists());
    }

    #[test]
    fn missing_file_is_a_read_error() {
        let err = read_vtu(Path::new("/nonexistent/washout.vtu")).unwrap_err();
        assert!(matches!(err, IoError::Read { .. }), "{err}");
    }
}
