//! Every `.pvd` the pipeline writes is read back by an independent reader (issue 7): Python's
//! own XML parser for the collection, meshio for each fluid frame and VTK's
//! `vtkXMLPolyDataReader` for a body's surfaces (`python3 -m pip install meshio numpy vtk`, as
//! `.ci/run` does; a missing reader fails the test). The frames must be the ones the case
//! asks for — one at t = 0 and one at the first step at or after each multiple of
//! `output.frame_interval` up to the end — with the fluid's fields on every point, and in a
//! case with a moving body its surface (`<body>.pvd`) and every wall particle (`walls.pvd`,
//! the body's moving, the fixed walls' not) at the same times.

mod common;

use std::path::Path;
use std::process::Command;

const INSTALL: &str = "python3 -m pip install meshio numpy vtk";

const PY_CHECK: &str = r#"
import sys, os, json
import xml.etree.ElementTree as ET
try:
    import meshio, numpy as np
except ImportError as e:
    sys.exit(f"independent reader missing ({e})")
pvd, interval, end, dt_max, dim = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), int(sys.argv[5])
root = ET.parse(pvd).getroot()
assert root.tag == "VTKFile" and root.get("type") == "Collection", root.attrib
sets = root.find("Collection").findall("DataSet")
times = [float(s.get("timestep")) for s in sets]
expected = int(round(end / interval)) + 1
assert len(sets) == expected, (len(sets), expected)
for k, t in enumerate(times):
    # frame k at the first step at or after k·interval: within one step after it
    assert k * interval - 1e-9 <= t <= k * interval + dt_max, (k, t)
assert all(b > a for a, b in zip(times, times[1:])), times
fields = {"velocity": 3, "pressure": 1, "density": 1, "free_surface": 1, "id": 1}
n0 = None
for s in sets:
    m = meshio.read(os.path.join(os.path.dirname(pvd), s.get("file")))
    n = m.points.shape[0]
    n0 = n0 or n
    assert n == n0, (n, n0)
    for name, comps in fields.items():
        a = np.asarray(m.point_data[name])
        assert a.shape[0] == n and (a.size // n) == comps, (name, a.shape)
    if dim == 2:
        assert abs(m.points[:, 1]).max() == 0.0, "a 2D case lives in the x-z plane"
    ids = np.asarray(m.point_data["id"]).ravel()
    assert len(set(ids.tolist())) == n, "particle ids are not unique"
bodies = [a.split(":") for a in sys.argv[6:]]
if bodies:
    w = ET.parse(os.path.join(os.path.dirname(pvd), "walls.pvd")).getroot().find("Collection").findall("DataSet")
    assert [float(s.get("timestep")) for s in w] == times, "walls.pvd"
    frames = [meshio.read(os.path.join(os.path.dirname(pvd), s.get("file"))) for s in w]
    for m in frames:
        assert m.points.shape == frames[0].points.shape, "walls frames differ in size"
        for name, comps in {"normal": 3, "distance": 1, "pressure": 1, "velocity": 3, "solid": 1, "side": 1}.items():
            a = np.asarray(m.point_data[name])
            assert a.shape[0] == m.points.shape[0] and a.size // a.shape[0] == comps, (name, a.shape)
    solid = np.asarray(frames[0].point_data["solid"]).ravel()
    moved = np.abs(frames[-1].points - frames[0].points).max(axis=1)
    for _, k in bodies:
        on = solid == int(k)
        assert on.any() and moved[on].max() > 0.0, f"the wall particles of solid {k} do not move"
    assert moved[~np.isin(solid, [int(k) for _, k in bodies])].max() == 0.0, "a fixed wall moved"
for body, _ in bodies:
    b = ET.parse(os.path.join(os.path.dirname(pvd), body + ".pvd")).getroot().find("Collection").findall("DataSet")
    assert [float(s.get("timestep")) for s in b] == times, body
    import vtk
    for s in b:
        r = vtk.vtkXMLPolyDataReader()
        r.SetFileName(os.path.join(os.path.dirname(pvd), s.get("file")))
        r.Update()
        assert r.GetErrorCode() == 0, s.get("file")
        poly = r.GetOutput()
        assert poly.GetNumberOfPolys() > 0, s.get("file")
        assert poly.GetCellData().GetArray("normal") is not None, s.get("file")
print(json.dumps({"frames": len(sets), "points": n0, "times": times, "bodies": bodies}))
"#;

fn read_back(
    pvd: &Path,
    interval: f64,
    end: f64,
    dt_max: f64,
    dim: usize,
    bodies: &[String],
) -> String {
    let out = Command::new("python3")
        .args(["-c", PY_CHECK])
        .arg(pvd)
        .args([interval, end, dt_max].map(|x| x.to_string()))
        .arg(dim.to_string())
        .args(bodies)
        .output()
        .unwrap_or_else(|e| {
            panic!("python3 does not run ({e}): install Python 3, then `{INSTALL}`")
        });
    assert!(
        out.status.success(),
        "the independent reader rejected {} (needs `{INSTALL}`): {}",
        pvd.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Simulates `case` with `sets` into a fresh folder and checks its fluid.pvd.
fn simulate_and_read_back(case: &str, tag: &str, sets: &[&str], interval: f64, end: f64) {
    let dir = common::temp_dir(tag);
    let mut cmd = Command::new(common::exe());
    cmd.arg("--out").arg(&dir).arg("-q").arg("simulate");
    cmd.arg(common::root().join("cases").join(case));
    for s in sets {
        cmd.args(["--set", s]);
    }
    cmd.args(["--set", &format!("output.frame_interval={interval}")]);
    cmd.args(["--set", &format!("simulate.end_time={end}")]);
    let out = cmd.output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let c = common::case(case, sets);
    let stage = dir.join(&c.name).join("simulate");
    let (header, rows) = washout::io::read_csv(&stage.join("solver.csv")).unwrap();
    let k = header.iter().position(|h| h == "dt").unwrap();
    let dt_max = rows.iter().map(|r| r[k]).fold(0.0, f64::max);
    let bodies: Vec<String> = c
        .bodies
        .iter()
        .zip(&c.wall_names)
        .enumerate()
        .filter(|(_, (b, _))| b.is_some())
        .map(|(k, (_, n))| format!("{n}:{k}"))
        .collect();
    let report = read_back(
        &stage.join("fluid.pvd"),
        interval,
        end,
        dt_max,
        c.dimension,
        &bodies,
    );
    eprintln!("{case}: {report}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn fluid_pvd_of_a_2d_run_reads_back_with_meshio() {
    simulate_and_read_back(
        "hydrostatic_2d.yaml",
        "pvd2d",
        &["resolution.d0=0.1"],
        0.01,
        0.05,
    );
}

#[test]
fn fluid_pvd_of_a_3d_run_reads_back_with_meshio() {
    simulate_and_read_back(
        "hydrostatic_3d.yaml",
        "pvd3d",
        &["resolution.d0=0.1"],
        0.01,
        0.03,
    );
}

/// A moving body's `<body>.pvd`: its surfaces at the fluid's frame times, triangles with
/// their normals; `walls.pvd`: the wall particles with the body's in its pose.
#[test]
fn a_moving_body_pvd_reads_back_with_meshio() {
    // Spun about its pivot, so that its wall particles move from frame to frame.
    simulate_and_read_back(
        "pivoted_box_2d.yaml",
        "pvdbody",
        &[
            "resolution.d0=0.02",
            "walls[1].body.angular_velocity=[0,0.5,0]",
        ],
        0.02,
        0.06,
    );
}
