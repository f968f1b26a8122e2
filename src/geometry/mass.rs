//! Mass properties of a closed, outward-oriented triangle mesh by the divergence theorem:
//! D. Eberly, "Polyhedral Mass Properties (Revisited)", Geometric Tools, 2002 (after
//! B. Mirtich, J. Graphics Tools 1(2), 1996). Each triangle contributes exact polynomial
//! integrals of 1, x, y, z, x², y², z², xy, yz, zx over the enclosed volume.

use super::stl::RawMesh;

/// Mass, centre of mass and inertia tensor about the centre of mass (row-major, kg m²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties {
    pub volume: f64,
    pub mass: f64,
    pub centre: [f64; 3],
    pub inertia: [[f64; 3]; 3],
}

/// The ten volume integrals [1, x, y, z, x², y², z², xy, yz, zx] (Eberly 2002, §3).
fn integrals(mesh: &RawMesh) -> [f64; 10] {
    let sub = |w0: f64, w1: f64, w2: f64| {
        let t0 = w0 + w1;
        let f1 = t0 + w2;
        let t1 = w0 * w0;
        let t2 = t1 + w1 * t0;
        let f2 = t2 + w2 * f1;
        let f3 = w0 * t1 + w1 * t2 + w2 * f2;
        let g0 = f2 + w0 * (f1 + w0);
        let g1 = f2 + w1 * (f1 + w1);
        let g2 = f2 + w2 * (f1 + w2);
        (f1, f2, f3, g0, g1, g2)
    };
    let mut s = [0.0; 10];
    for f in &mesh.faces {
        let [p0, p1, p2] = f.map(|i| mesh.vertices[i as usize]);
        let d = mesh.face_cross(f);
        let (f1x, f2x, f3x, g0x, g1x, g2x) = sub(p0[0], p1[0], p2[0]);
        let (_f1y, f2y, f3y, g0y, g1y, g2y) = sub(p0[1], p1[1], p2[1]);
        let (_f1z, f2z, f3z, g0z, g1z, g2z) = sub(p0[2], p1[2], p2[2]);
        s[0] += d[0] * f1x;
        s[1] += d[0] * f2x;
        s[2] += d[1] * f2y;
        s[3] += d[2] * f2z;
        s[4] += d[0] * f3x;
        s[5] += d[1] * f3y;
        s[6] += d[2] * f3z;
        s[7] += d[0] * (p0[1] * g0x + p1[1] * g1x + p2[1] * g2x);
        s[8] += d[1] * (p0[2] * g0y + p1[2] * g1y + p2[2] * g2y);
        s[9] += d[2] * (p0[0] * g0z + p1[0] * g1z + p2[0] * g2z);
    }
    let scale = [
        1.0 / 6.0,
        1.0 / 24.0,
        1.0 / 24.0,
        1.0 / 24.0,
        1.0 / 60.0,
        1.0 / 60.0,
        1.0 / 60.0,
        1.0 / 120.0,
        1.0 / 120.0,
        1.0 / 120.0,
    ];
    std::array::from_fn(|k| s[k] * scale[k])
}

/// Signed enclosed volume: positive for outward normals.
pub fn signed_volume(mesh: &RawMesh) -> f64 {
    integrals(mesh)[0]
}

/// Mass properties of the solid at a uniform density [kg/m³].
pub fn mass_properties(mesh: &RawMesh, density: f64) -> MassProperties {
    let i = integrals(mesh);
    let volume = i[0];
    let mass = density * volume;
    let c = [i[1] / volume, i[2] / volume, i[3] / volume];
    let ixx = density * (i[5] + i[6]) - mass * (c[1] * c[1] + c[2] * c[2]);
    let iyy = density * (i[4] + i[6]) - mass * (c[2] * c[2] + c[0] * c[0]);
    let izz = density * (i[4] + i[5]) - mass * (c[0] * c[0] + c[1] * c[1]);
    let ixy = -(density * i[7] - mass * c[0] * c[1]);
    let iyz = -(density * i[8] - mass * c[1] * c[2]);
    let ixz = -(density * i[9] - mass * c[2] * c[0]);
    MassProperties {
        volume,
        mass,
        centre: c,
        inertia: [[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]],
    }
}

/// Mass properties of equal cubic cells of side d₀ centred on the points (the particle
/// estimate the summary compares with); each cell adds its own m d₀²/6 about its axes.
pub fn point_mass_properties(points: &[[f64; 3]], d0: f64, density: f64) -> MassProperties {
    let n = points.len() as f64;
    let cell_volume = d0 * d0 * d0;
    let m = density * cell_volume;
    let mut c = [0.0; 3];
    for p in points {
        for k in 0..3 {
            c[k] += p[k] / n;
        }
    }
    let mut inertia = [[0.0; 3]; 3];
    for p in points {
        let r = [p[0] - c[0], p[1] - c[1], p[2] - c[2]];
        let r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
        for a in 0..3 {
            for b in 0..3 {
                let delta = if a == b { r2 + d0 * d0 / 6.0 } else { 0.0 };
                inertia[a][b] += m * (delta - r[a] * r[b]);
            }
        }
    }
    MassProperties {
        volume: n * cell_volume,
        mass: n * m,
        centre: c,
        inertia,
    }
}
