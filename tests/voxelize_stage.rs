//! The voxelize stage's files: the particle file round-trips and detects corruption, and the
//! .vtu/.vtp files are read back by independent readers (Python meshio for .vtu, VTK's
//! `vtkXMLPolyDataReader` for .vtp; `python3 -m pip install meshio numpy vtk`, as `.ci/run`
//! does). A missing reader fails the test: a skipped check is no check.

use std::path::{Path, PathBuf};
use std::process::Command;
use washout::config::load_case;
use washout::config::model::Solid;
use washout::io::particles_file;
use washout::particles::{FluidSet, WallSet};
use washout::stages::voxelize;

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/config/good")
        .join(name)
}

fn out_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("washout-voxelize-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn same<const D: usize>(a: &(FluidSet<D>, WallSet<D>), b: &(FluidSet<D>, WallSet<D>)) {
    assert_eq!(a.0.pos, b.0.pos);
    assert_eq!(a.0.vel, b.0.vel);
    assert_eq!(a.1.pos, b.1.pos);
    assert_eq!(a.1.normal, b.1.normal);
    assert_eq!(a.1.dist, b.1.dist);
    assert_eq!(a.1.marker, b.1.marker);
    assert_eq!(a.1.solid, b.1.solid);
    assert_eq!(a.1.side, b.1.side);
}

/// How to get the independent readers; a missing one fails the test.
const INSTALL: &str = "python3 -m pip install meshio numpy vtk";

const PY_CHECK: &str = r#"
import sys, json
try:
    import meshio, numpy as np, vtk
    from vtk.util.numpy_support import vtk_to_numpy
except ImportError as e:
    sys.exit(f"independent reader missing ({e})")
d, nw, nv, nf = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
w = meshio.read(d + "/walls.vtu")
assert w.points.shape == (nw, 3), w.points.shape
for k in ("normal", "distance", "solid", "side"):
    assert k in w.point_data, k
n = w.point_data["normal"]
assert abs((n * n).sum(axis=1) - 1).max() < 1e-9
assert (w.point_data["distance"] > 0).all()
m = meshio.read(d + "/markers.vtu")
assert sorted(m.point_data) == ["normal"], sorted(m.point_data)
x = w.points + 2 * w.point_data["distance"][:, None] * n
assert abs(m.points - x).max() < 1e-9
r = vtk.vtkXMLPolyDataReader()
r.SetFileName(d + "/surface_1.vtp")
r.Update()
assert r.GetErrorCode() == 0, r.GetErrorCode()
s = r.GetOutput()
assert (s.GetNumberOfPoints(), s.GetNumberOfPolys(), s.GetNumberOfCells()) == (nv, nf, nf), (
    s.GetNumberOfPoints(), s.GetNumberOfPolys(), s.GetNumberOfCells())
assert all(s.GetCellType(c) == vtk.VTK_TRIANGLE for c in range(nf))
names = [s.GetCellData().GetArrayName(k) for k in range(s.GetCellData().GetNumberOfArrays())]
assert names == ["normal"], names
normal = vtk_to_numpy(s.GetCellData().GetArray("normal"))
assert normal.shape == (nf, 3), normal.shape
assert abs((normal * normal).sum(axis=1) - 1).max() < 1e-9
p = vtk_to_numpy(s.GetPoints().GetData())
tri = vtk_to_numpy(s.GetPolys().GetConnectivityArray()).reshape(nf, 3)
cross = np.cross(p[tri[:, 1]] - p[tri[:, 0]], p[tri[:, 2]] - p[tri[:, 0]])
assert ((cross * normal).sum(axis=1) > 0).all(), "a face normal against its winding"
print(json.dumps({"walls": nw, "surface_points": nv, "surface_faces": nf}))
"#;

/// Read the stage's .vtu files back with meshio and `surface_1.vtp` with VTK's own
/// `vtkXMLPolyDataReader`, against the counts of walls and of the mesh of walls[1].
fn read_back_with_python(dir: &Path, walls: usize, case: &washout::config::model::Case) {
    let Solid::Mesh(mesh) = &case.walls[1] else {
        panic!("walls[1] is the girder mesh")
    };
    let surface = &mesh.geometry.solid.mesh;
    let out = Command::new("python3")
        .args(["-c", PY_CHECK])
        .arg(dir)
        .arg(walls.to_string())
        .arg(surface.vertices.len().to_string())
        .arg(surface.faces.len().to_string())
        .output()
        .unwrap_or_else(|e| {
            panic!("python3 does not run ({e}): install Python 3, then `{INSTALL}`")
        });
    assert!(
        out.status.success(),
        "the independent reader failed (needs `{INSTALL}`): {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn stage_files_of_a_3d_girder_case() {
    let case = load_case(&fixture("mesh_girder_3d.yaml"), &[]).expect("loads");
    let dir = out_dir("3d");
    let summary = voxelize::run::<3>(&case, &dir).expect("runs");
    for name in [
        "particles.bin",
        "walls.vtu",
        "markers.vtu",
        "surface_1.vtp",
        "voxelize.json",
    ] {
        assert!(dir.join(name).is_file(), "{name} missing");
    }
    let built = washout::scenario::build::<3>(&case, 3.0 * case.resolution.d0).expect("builds");
    let read = particles_file::read::<3>(&dir.join("particles.bin")).expect("reads back");
    same(&(built.0, built.1), &read);
    assert_eq!(read.1.len(), summary.walls);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("voxelize.json")).unwrap()).unwrap();
    assert_eq!(json["counts"]["walls"], summary.walls);
    assert_eq!(json["mass_properties"][0]["walls_index"], 1);
    assert_eq!(json["mass_properties"][0]["density_kg_m3"], 2400.0);
    assert!(json["warnings"]
        .as_array()
        .is_some_and(|w| w.len() == summary.warnings.len()));
    read_back_with_python(&dir, summary.walls, &case);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn stage_files_of_a_2d_girder_case() {
    let case = load_case(&fixture("mesh_girder_2d.yaml"), &[]).expect("loads");
    let dir = out_dir("2d");
    let summary = voxelize::run::<2>(&case, &dir).expect("runs");
    let read = particles_file::read::<2>(&dir.join("particles.bin")).expect("reads back");
    assert_eq!(read.1.len(), summary.walls);
    assert!(particles_file::read::<3>(&dir.join("particles.bin"))
        .unwrap_err()
        .to_string()
        .contains("a 2D particle file, expected 3D"));
    read_back_with_python(&dir, summary.walls, &case);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_corrupt_or_truncated_particle_file_is_an_error_not_a_panic() {
    let case = load_case(&fixture("mesh_girder_2d.yaml"), &[]).expect("loads");
    let (fluid, walls, _) = washout::scenario::build::<2>(&case, 0.015).expect("builds");
    let bytes = particles_file::encode(&fluid, &walls);
    let mut flipped = bytes.clone();
    flipped[100] ^= 1;
    let e = particles_file::decode::<2>(&flipped).unwrap_err();
    assert!(e.starts_with("checksum mismatch"), "{e}");
    for cut in [0, 7, 39, 100, bytes.len() - 1] {
        assert!(particles_file::decode::<2>(&bytes[..cut]).is_err());
    }
    let mut version = bytes.clone();
    version[8] = 9;
    let n = version.len() - 8;
    let sum = washout::stages::fnv1a(&version[..n]);
    version[n..].copy_from_slice(&sum.to_le_bytes());
    let e = particles_file::decode::<2>(&version).unwrap_err();
    assert!(e.contains("format version 9"), "{e}");
}

#[test]
fn resolution_advice_warns_below_3_across_the_thinnest_part_and_10_across_the_height() {
    use washout::voxelize::advice::advice;
    let fine = load_case(&fixture("mesh_girder_2d.yaml"), &[]).expect("loads");
    let (lines, warnings) = advice(&fine);
    assert_eq!(lines.len(), 1, "{lines:?}");
    assert!(warnings.is_empty(), "{warnings:?}");
    let set = [washout::config::parse_override("resolution.d0=0.02").expect("override")];
    let coarse = load_case(&fixture("mesh_girder_2d.yaml"), &set).expect("loads");
    let (_, warnings) = advice(&coarse);
    assert_eq!(warnings.len(), 2, "{warnings:?}");
    assert!(
        warnings[0].contains("particles across the thinnest part"),
        "{warnings:?}"
    );
    assert!(
        warnings[1].contains("2.5 particles across the girder height"),
        "{warnings:?}"
    );
}
