//! Mesh checks before anything is made from a mesh: finite coordinates, degenerate and
//! duplicate faces, watertightness (every edge shared by exactly two faces), consistent
//! orientation (each shared edge traversed once in each direction), and outward orientation
//! (positive signed volume; a mesh that is merely inverted is flipped with a warning). A mesh
//! that fails any of the first four cannot define an inside and is an error. Each problem is
//! reported with its count and the first few places.

use super::mass::signed_volume;
use super::stl::RawMesh;
use std::collections::HashMap;

/// How many places a message lists.
const SHOWN: usize = 3;

fn places<T: std::fmt::Debug>(count: usize, items: &[T]) -> String {
    let shown: Vec<String> = items.iter().take(SHOWN).map(|i| format!("{i:?}")).collect();
    let more = if count > SHOWN { ", ..." } else { "" };
    format!("{}{more}", shown.join(", "))
}

fn point(mesh: &RawMesh, i: u32) -> [f64; 3] {
    mesh.vertices[i as usize]
}

/// Largest extent of the vertices' bounding box.
pub fn extent(mesh: &RawMesh) -> f64 {
    (0..3)
        .map(|k| {
            let (lo, hi) = mesh
                .vertices
                .iter()
                .fold((f64::MAX, f64::MIN), |(lo, hi), v| {
                    (lo.min(v[k]), hi.max(v[k]))
                });
            hi - lo
        })
        .fold(0.0, f64::max)
}

fn finite(mesh: &RawMesh) -> Result<(), String> {
    let bad: Vec<usize> = (0..mesh.vertices.len())
        .filter(|&i| mesh.vertices[i].iter().any(|c| !c.is_finite()))
        .collect();
    if bad.is_empty() {
        return Ok(());
    }
    Err(format!(
        "{} vertices with non-finite coordinates (NaN or infinite), e.g. vertex {}: expected \
         finite numbers",
        bad.len(),
        places(bad.len(), &bad)
    ))
}

fn degenerate(mesh: &RawMesh) -> Result<(), String> {
    let size = extent(mesh);
    let bad: Vec<usize> = (0..mesh.faces.len())
        .filter(|&i| {
            let f = &mesh.faces[i];
            f[0] == f[1]
                || f[1] == f[2]
                || f[0] == f[2]
                || mesh.twice_area(f) <= 1e-14 * size * size
        })
        .collect();
    if bad.is_empty() {
        return Ok(());
    }
    let at: Vec<[f64; 3]> = bad.iter().map(|&i| point(mesh, mesh.faces[i][0])).collect();
    Err(format!(
        "{} degenerate faces (zero area or a repeated vertex), e.g. face {} at {}: remove them \
         in the CAD export",
        bad.len(),
        places(bad.len(), &bad),
        places(bad.len(), &at)
    ))
}

fn duplicates(mesh: &RawMesh) -> Result<(), String> {
    let mut seen: HashMap<[u32; 3], usize> = HashMap::new();
    let mut bad = Vec::new();
    for (i, f) in mesh.faces.iter().enumerate() {
        let mut key = *f;
        key.sort_unstable();
        if let Some(&first) = seen.get(&key) {
            bad.push((first, i));
        } else {
            seen.insert(key, i);
        }
    }
    if bad.is_empty() {
        return Ok(());
    }
    Err(format!(
        "{} duplicate faces (same three vertices), e.g. faces {}: remove the copies",
        bad.len(),
        places(bad.len(), &bad)
    ))
}

/// Watertight and consistently oriented: each undirected edge in exactly two faces, which
/// traverse it in opposite directions.
fn topology(mesh: &RawMesh) -> Result<(), String> {
    let mut edges: HashMap<(u32, u32), Vec<bool>> = HashMap::new();
    for f in &mesh.faces {
        for k in 0..3 {
            let (a, b) = (f[k], f[(k + 1) % 3]);
            edges.entry((a.min(b), a.max(b))).or_default().push(a < b);
        }
    }
    let mut keys: Vec<_> = edges.keys().copied().collect();
    keys.sort_unstable();
    let at = |e: &(u32, u32)| (point(mesh, e.0), point(mesh, e.1));
    let open: Vec<_> = keys
        .iter()
        .filter(|e| edges[*e].len() == 1)
        .map(at)
        .collect();
    if !open.is_empty() {
        return Err(format!(
            "not watertight: {} open edges (in only one face), e.g. edge {}: close the holes",
            open.len(),
            places(open.len(), &open)
        ));
    }
    let shared: Vec<_> = keys
        .iter()
        .filter(|e| edges[*e].len() > 2)
        .map(at)
        .collect();
    if !shared.is_empty() {
        return Err(format!(
            "not manifold: {} edges in more than two faces, e.g. edge {}: separate the touching \
             parts",
            shared.len(),
            places(shared.len(), &shared)
        ));
    }
    let flipped: Vec<_> = keys
        .iter()
        .filter(|e| edges[*e][0] == edges[*e][1])
        .map(at)
        .collect();
    if !flipped.is_empty() {
        return Err(format!(
            "inconsistently oriented: {} edges whose two faces run the same way, e.g. edge {}: \
             some faces are flipped; re-orient the faces consistently",
            flipped.len(),
            places(flipped.len(), &flipped)
        ));
    }
    Ok(())
}

/// Bounding-box size [m] outside which a mesh's declared units are suspicious.
pub const PLAUSIBLE_SIZE: (f64, f64) = (1e-3, 1e3);

/// Checks a mesh (already in metres) and fixes a globally inverted one. Returns the warnings.
pub fn check(mesh: &mut RawMesh, units: &str) -> Result<Vec<String>, String> {
    finite(mesh)?;
    degenerate(mesh)?;
    duplicates(mesh)?;
    topology(mesh)?;
    let mut warnings = Vec::new();
    let volume = signed_volume(mesh);
    let size = extent(mesh);
    if volume.abs() <= 1e-12 * size.powi(3) {
        return Err(format!(
            "encloses no volume (signed volume {volume:.3e} m3): expected a closed solid"
        ));
    }
    if volume < 0.0 {
        for f in &mut mesh.faces {
            f.swap(1, 2);
        }
        warnings.push(format!(
            "inverted: the faces' normals point inwards (signed volume {volume:.6e} m3); \
             all {} faces were flipped",
            mesh.faces.len()
        ));
    }
    if !(PLAUSIBLE_SIZE.0..=PLAUSIBLE_SIZE.1).contains(&size) {
        warnings.push(format!(
            "suspicious size for `units: {units}`: the mesh is {size:.4e} m across, outside \
             [{:e}, {:e}] m; check the units",
            PLAUSIBLE_SIZE.0, PLAUSIBLE_SIZE.1
        ));
    }
    Ok(warnings)
}
