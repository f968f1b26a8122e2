//! A closed triangle mesh as a solid: signed distance and unit normal into the fluid.
//!
//! The closest point c on the surface comes from parry3d-f64 (BVH projection). Its sign comes
//! from the angle-weighted pseudo-normal of the closest feature (face, edge or vertex), which
//! is exact for closed, consistently oriented meshes: J. A. Bærentzen, H. Aanæs, "Signed
//! distance computation using the angle weighted pseudonormal", IEEE TVCG 11(3), 2005. The
//! normal is the face normal when c lies inside a face, and (x − c)/|x − c| oriented into the
//! fluid when c is on an edge or a vertex, so markers x + 2|s| n̂ of particles under a convex
//! edge or corner reflect through that edge or corner point (DESIGN §2).

use super::checks;
use super::mass::{mass_properties, MassProperties};
use super::stl::RawMesh;
use super::transform::Placement;
use super::MeshError;
use parry3d_f64::math::Vector as V3;
use parry3d_f64::query::{PointQueryWithLocation, Ray, RayCast};
use parry3d_f64::shape::{TriMesh, TriMeshFlags};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// Barycentric tolerance below which the closest point counts as on an edge or vertex.
const ON_FEATURE: f64 = 1e-9;

/// Barycentric coordinates (λ₀, λ₁, λ₂) of a point in a face's plane, the Gram determinant
/// of the face's edges from its first vertex (≤ 0: degenerate), and the longer of those edges.
pub struct Barycentric {
    pub lambda: [f64; 3],
    pub denom: f64,
    pub longest_edge: f64,
}

pub struct MeshSolid {
    /// The file it came from (for messages).
    pub source: PathBuf,
    /// Vertices [m] in the case frame and faces, outward-oriented after the checks.
    pub mesh: RawMesh,
    /// Problems that were fixed or only look suspicious.
    pub warnings: Vec<String>,
    pub lo: [f64; 3],
    pub hi: [f64; 3],
    trimesh: TriMesh,
    face_normal: Vec<V3>,
    /// Pseudo-normal of edge k (from vertex k to k+1) of each face: the sum of its two faces'.
    edge_normal: Vec<[V3; 3]>,
    /// Angle-weighted pseudo-normal of each vertex.
    vertex_normal: Vec<V3>,
}

/// Prints the file, the face count and a hash of the placed vertices, so that a stage's input
/// hash (built from the Debug text of the case) changes when the mesh file does.
impl std::fmt::Debug for MeshSolid {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let bytes: Vec<u8> = self
            .mesh
            .vertices
            .iter()
            .flatten()
            .flat_map(|c| c.to_le_bytes())
            .collect();
        write!(
            f,
            "MeshSolid({}, {} faces, {:016x})",
            self.source.display(),
            self.mesh.faces.len(),
            crate::stages::fnv1a(&bytes)
        )
    }
}

fn v3(p: [f64; 3]) -> V3 {
    V3::new(p[0], p[1], p[2])
}

impl MeshSolid {
    /// Reads, places and checks a mesh file.
    pub fn load(path: &Path, placement: &Placement) -> Result<Self, MeshError> {
        let mut mesh = super::import::read(path)?;
        placement.apply(&mut mesh.vertices);
        Self::from_mesh(mesh, path, placement.units.name())
    }

    /// Checks a mesh already in metres and prepares the distance queries.
    pub fn from_mesh(mut mesh: RawMesh, source: &Path, units: &str) -> Result<Self, MeshError> {
        let warnings = checks::check(&mut mesh, units).map_err(|m| MeshError::new(source, m))?;
        let vertices: Vec<V3> = mesh.vertices.iter().map(|&p| v3(p)).collect();
        let trimesh =
            TriMesh::with_flags(vertices.clone(), mesh.faces.clone(), TriMeshFlags::empty())
                .map_err(|e| MeshError::new(source, format!("cannot index the mesh: {e:?}")))?;
        let face_normal: Vec<V3> = mesh
            .faces
            .iter()
            .map(|f| {
                let [a, b, c] = f.map(|i| vertices[i as usize]);
                (b - a).cross(c - a).normalize()
            })
            .collect();
        let mut by_edge: HashMap<(u32, u32), V3> = HashMap::new();
        let mut vertex_normal = vec![V3::ZERO; vertices.len()];
        for (fi, f) in mesh.faces.iter().enumerate() {
            for k in 0..3 {
                let (a, b) = (f[k], f[(k + 1) % 3]);
                *by_edge.entry((a.min(b), a.max(b))).or_insert(V3::ZERO) += face_normal[fi];
                let p = vertices[a as usize];
                let e1 = (vertices[b as usize] - p).normalize();
                let e2 = (vertices[f[(k + 2) % 3] as usize] - p).normalize();
                let angle = e1.dot(e2).clamp(-1.0, 1.0).acos();
                vertex_normal[a as usize] += face_normal[fi] * angle;
            }
        }
        let edge_normal = mesh
            .faces
            .iter()
            .map(|f| {
                std::array::from_fn(|k| {
                    let (a, b) = (f[k], f[(k + 1) % 3]);
                    by_edge[&(a.min(b), a.max(b))]
                })
            })
            .collect();
        let lo =
            std::array::from_fn(|k| mesh.vertices.iter().map(|v| v[k]).fold(f64::MAX, f64::min));
        let hi =
            std::array::from_fn(|k| mesh.vertices.iter().map(|v| v[k]).fold(f64::MIN, f64::max));
        Ok(MeshSolid {
            source: source.to_path_buf(),
            mesh,
            warnings,
            lo,
            hi,
            trimesh,
            face_normal,
            edge_normal,
            vertex_normal,
        })
    }

    pub fn mass_properties(&self, density: f64) -> MassProperties {
        mass_properties(&self.mesh, density)
    }

    /// Closest point on the surface, the face it lies on, and the pseudo-normal there; `true`
    /// when it lies inside the face (not on an edge or vertex).
    fn closest(&self, x: V3) -> (V3, usize, V3, bool) {
        let (proj, (face, _)) = self.trimesh.project_local_point_and_get_location(x, false);
        let fi = face as usize;
        let f = self.mesh.faces[fi];
        let p = proj.point;
        let lambda = self.barycentric(fi, [p.x, p.y, p.z]).lambda;
        if let Some(k) = (0..3).find(|&k| lambda[k] > 1.0 - ON_FEATURE) {
            return (p, fi, self.vertex_normal[f[k] as usize], false);
        }
        // Edge k runs from vertex k to k+1, opposite vertex k+2.
        if let Some(k) = (0..3).find(|&k| lambda[(k + 2) % 3] < ON_FEATURE) {
            return (p, fi, self.edge_normal[fi][k], false);
        }
        (p, fi, self.face_normal[fi], true)
    }

    /// Barycentric coordinates of p in the plane of face `fi` (Ericson, Real-Time Collision
    /// Detection, §3.4).
    pub fn barycentric(&self, fi: usize, p: [f64; 3]) -> Barycentric {
        let [a, b, c] = self.mesh.faces[fi].map(|i| v3(self.mesh.vertices[i as usize]));
        let (v0, v1, v2) = (b - a, c - a, v3(p) - a);
        let (d00, d01, d11) = (v0.dot(v0), v0.dot(v1), v1.dot(v1));
        let (d20, d21) = (v2.dot(v0), v2.dot(v1));
        let denom = d00 * d11 - d01 * d01;
        let l1 = (d11 * d20 - d01 * d21) / denom;
        let l2 = (d00 * d21 - d01 * d20) / denom;
        Barycentric {
            lambda: [1.0 - l1 - l2, l1, l2],
            denom,
            longest_edge: d00.max(d11).sqrt(),
        }
    }

    /// (signed distance, unit normal into the fluid, closest face) at x; negative inside.
    pub fn distance_face(&self, x: [f64; 3]) -> (f64, [f64; 3], usize) {
        let x = v3(x);
        let (c, face, pseudo, on_face) = self.closest(x);
        let r = x - c;
        let dist = r.length();
        let inside = r.dot(pseudo) < 0.0;
        let s = if inside { -dist } else { dist };
        let n = if on_face || dist <= 1e-12 * (1.0 + c.length()) {
            if on_face {
                self.face_normal[face]
            } else {
                pseudo.normalize()
            }
        } else if inside {
            -r / dist
        } else {
            r / dist
        };
        (s, [n.x, n.y, n.z], face)
    }

    /// Thinnest part: the shortest distance from a face's centroid, inwards along its normal,
    /// to the opposite surface, over all faces (a web's or a plate's thickness).
    pub fn thinnest(&self) -> f64 {
        let size = super::checks::extent(&self.mesh);
        self.mesh
            .faces
            .iter()
            .enumerate()
            .filter_map(|(fi, f)| {
                let [a, b, c] = f.map(|i| v3(self.mesh.vertices[i as usize]));
                let inward = -self.face_normal[fi];
                let start = (a + b + c) / 3.0 + inward * (1e-9 * size);
                let ray = Ray::new(start, inward);
                self.trimesh.cast_local_ray(&ray, 2.0 * size, false)
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// Outward unit normal of a face.
    pub fn face_normal(&self, face: usize) -> [f64; 3] {
        let n = self.face_normal[face];
        [n.x, n.y, n.z]
    }
}
