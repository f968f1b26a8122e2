//! A 3D mesh sliced by the plane y = y₀ into its cross-section in the x–z plane (DESIGN §2:
//! a 2D case lives in x–z), as oriented segments with outward normals, and the 2D signed
//! distance to it: closest point over the segments, inside by crossing parity of a ray along
//! +x with half-open vertex rules (Shimrat 1962 / PNPOLY), so lattice points level with a
//! polygon vertex are counted once.

use super::mesh::MeshSolid;

#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    pub a: [f64; 2],
    pub b: [f64; 2],
    /// Outward unit normal (x, z), from the cut face's normal.
    pub normal: [f64; 2],
}

/// Mass properties of a 2D section per unit depth (kg/m, m, kg·m²/m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionMass {
    pub area: f64,
    pub mass_per_depth: f64,
    /// Centroid (x, z).
    pub centre: [f64; 2],
    /// Moment of inertia about the y axis through the centroid, per unit depth.
    pub inertia_y_per_depth: f64,
}

impl SectionMass {
    /// The same properties of equal square cells of side d₀ centred on `points` (x, z): the
    /// particle estimate; each cell adds its own m d₀²/6 about its centre.
    pub fn of_cells(points: &[[f64; 2]], d0: f64, density: f64) -> Self {
        let n = points.len() as f64;
        let m = density * d0 * d0;
        let mut c = [0.0; 2];
        for p in points {
            c[0] += p[0] / n;
            c[1] += p[1] / n;
        }
        let inertia: f64 = points
            .iter()
            .map(|p| m * ((p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2) + d0 * d0 / 6.0))
            .sum();
        SectionMass {
            area: n * d0 * d0,
            mass_per_depth: n * m,
            centre: c,
            inertia_y_per_depth: inertia,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Section {
    pub y: f64,
    pub segments: Vec<Segment>,
}

impl Section {
    /// Slices a checked mesh; `None` when the plane misses it. A vertex on the plane counts
    /// as on the +y side, so the cut of a closed mesh is a set of closed polygons.
    pub fn slice(solid: &MeshSolid, y: f64) -> Option<Self> {
        let mesh = &solid.mesh;
        let mut segments = Vec::new();
        for (fi, f) in mesh.faces.iter().enumerate() {
            let p = f.map(|i| mesh.vertices[i as usize]);
            let above = p.map(|v| v[1] >= y);
            let mut cut = Vec::with_capacity(2);
            for k in 0..3 {
                let (u, w) = (p[k], p[(k + 1) % 3]);
                if above[k] != above[(k + 1) % 3] {
                    let t = (y - u[1]) / (w[1] - u[1]);
                    cut.push([u[0] + t * (w[0] - u[0]), u[2] + t * (w[2] - u[2])]);
                }
            }
            let n3 = solid.face_normal(fi);
            let len = n3[0].hypot(n3[2]);
            if cut.len() != 2 || len < 1e-12 {
                continue;
            }
            let normal = [n3[0] / len, n3[2] / len];
            let (a, b) = (cut[0], cut[1]);
            if (b[0] - a[0]).hypot(b[1] - a[1]) > 0.0 {
                segments.push(Segment { a, b, normal });
            }
        }
        (!segments.is_empty()).then_some(Section { y, segments })
    }

    /// Crossing parity of the ray from x along +x.
    pub fn contains(&self, x: [f64; 2]) -> bool {
        let mut inside = false;
        for s in &self.segments {
            let (a, b) = (s.a, s.b);
            if (a[1] > x[1]) != (b[1] > x[1]) {
                let t = (x[1] - a[1]) / (b[1] - a[1]);
                if a[0] + t * (b[0] - a[0]) > x[0] {
                    inside = !inside;
                }
            }
        }
        inside
    }

    /// (signed distance, unit normal into the fluid, closest segment) at x; negative inside.
    pub fn distance_segment(&self, x: [f64; 2]) -> (f64, [f64; 2], usize) {
        let mut best = (f64::INFINITY, [0.0; 2], 0usize, false);
        for (i, s) in self.segments.iter().enumerate() {
            let d = [s.b[0] - s.a[0], s.b[1] - s.a[1]];
            let t = ((x[0] - s.a[0]) * d[0] + (x[1] - s.a[1]) * d[1]) / (d[0] * d[0] + d[1] * d[1]);
            let interior = t > 0.0 && t < 1.0;
            let t = t.clamp(0.0, 1.0);
            let c = [s.a[0] + t * d[0], s.a[1] + t * d[1]];
            let dist = (x[0] - c[0]).hypot(x[1] - c[1]);
            if dist < best.0 {
                best = (dist, c, i, interior);
            }
        }
        let (dist, c, i, interior) = best;
        let inside = self.contains(x);
        let s = if inside { -dist } else { dist };
        let n = if interior || dist <= 1e-12 * (1.0 + c[0].hypot(c[1])) {
            self.segments[i].normal
        } else {
            let sign = if inside { -1.0 } else { 1.0 };
            [sign * (x[0] - c[0]) / dist, sign * (x[1] - c[1]) / dist]
        };
        (s, n, i)
    }

    /// Thinnest part: the shortest distance from a segment's midpoint, inwards along its
    /// normal, to another segment.
    pub fn thinnest(&self) -> f64 {
        let mut best = f64::INFINITY;
        for (i, s) in self.segments.iter().enumerate() {
            let m = [(s.a[0] + s.b[0]) / 2.0, (s.a[1] + s.b[1]) / 2.0];
            let dir = [-s.normal[0], -s.normal[1]];
            for (j, o) in self.segments.iter().enumerate() {
                let e = [o.b[0] - o.a[0], o.b[1] - o.a[1]];
                let den = dir[0] * e[1] - dir[1] * e[0];
                if i == j || den.abs() < 1e-15 {
                    continue;
                }
                let w = [o.a[0] - m[0], o.a[1] - m[1]];
                let t = (w[0] * e[1] - w[1] * e[0]) / den;
                let u = (w[0] * dir[1] - w[1] * dir[0]) / den;
                if t > 0.0 && (0.0..=1.0).contains(&u) {
                    best = best.min(t);
                }
            }
        }
        best
    }

    /// The segments as counter-clockwise edges (outward normal on their right).
    fn ccw_edges(&self) -> impl Iterator<Item = ([f64; 2], [f64; 2])> + '_ {
        self.segments.iter().map(|s| {
            let d = [s.b[0] - s.a[0], s.b[1] - s.a[1]];
            let right = [d[1], -d[0]];
            if right[0] * s.normal[0] + right[1] * s.normal[1] >= 0.0 {
                (s.a, s.b)
            } else {
                (s.b, s.a)
            }
        })
    }

    /// Enclosed area by the shoelace formula over the oriented segments.
    pub fn area(&self) -> f64 {
        self.ccw_edges()
            .map(|(a, b)| 0.5 * (a[0] * b[1] - b[0] * a[1]))
            .sum()
    }

    /// Mass properties per unit depth (along y) of the section of the given density, by
    /// Green's theorem over the edges (the polygon moments of Steger 1996): area, centroid
    /// (x, z) and the moment of inertia about the y axis through the centroid,
    /// ρ ∫ (x² + z²) dA − ρ A |c|².
    pub fn mass_properties(&self, density: f64) -> SectionMass {
        let (mut area, mut cx, mut cz, mut ixx, mut izz) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for (a, b) in self.ccw_edges() {
            let c = a[0] * b[1] - b[0] * a[1];
            area += 0.5 * c;
            cx += (a[0] + b[0]) * c / 6.0;
            cz += (a[1] + b[1]) * c / 6.0;
            izz += (a[0] * a[0] + a[0] * b[0] + b[0] * b[0]) * c / 12.0;
            ixx += (a[1] * a[1] + a[1] * b[1] + b[1] * b[1]) * c / 12.0;
        }
        let centre = [cx / area, cz / area];
        let polar = ixx + izz - area * (centre[0] * centre[0] + centre[1] * centre[1]);
        SectionMass {
            area,
            mass_per_depth: density * area,
            centre,
            inertia_y_per_depth: density * polar,
        }
    }

    /// Bounding box (x, z) of the section.
    pub fn bounds(&self) -> ([f64; 2], [f64; 2]) {
        let mut lo = [f64::MAX; 2];
        let mut hi = [f64::MIN; 2];
        for s in &self.segments {
            for p in [s.a, s.b] {
                for k in 0..2 {
                    lo[k] = lo[k].min(p[k]);
                    hi[k] = hi[k].max(p[k]);
                }
            }
        }
        (lo, hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::generate;
    use std::path::Path;

    fn section(mesh: crate::geometry::stl::RawMesh) -> Section {
        let solid = MeshSolid::from_mesh(mesh, Path::new("t.stl"), "m").expect("valid");
        Section::slice(&solid, 0.0).expect("cut")
    }

    #[test]
    fn thinnest_part_and_area_of_model_sections() {
        let rect = section(generate::girder_rect_model());
        assert!(
            (rect.thinnest() - 0.05).abs() < 1e-12,
            "{}",
            rect.thinnest()
        );
        assert!((rect.area() - 0.005).abs() < 1e-12);
        let trapezoid = section(generate::girder_trapezoid_model());
        assert!((trapezoid.area() - 0.004).abs() < 1e-12);
        // Conservative next to its acute corners: a chord from the slanted side to the top.
        let t = trapezoid.thinnest();
        assert!(t > 0.02 && t <= 0.05 + 1e-12, "{t}");
    }

    #[test]
    fn section_mass_properties_match_a_rectangle_exactly_and_a_fine_cell_sum() {
        let rect = section(generate::girder_rect_model());
        let (lo, hi) = rect.bounds();
        let (b, h) = (hi[0] - lo[0], hi[1] - lo[1]);
        let m = rect.mass_properties(2500.0);
        let exact_inertia = 2500.0 * b * h * (b * b + h * h) / 12.0;
        assert!((m.mass_per_depth - 2500.0 * b * h).abs() < 1e-9);
        assert!((m.centre[0] - 0.5 * (lo[0] + hi[0])).abs() < 1e-12);
        assert!((m.centre[1] - 0.5 * (lo[1] + hi[1])).abs() < 1e-12);
        assert!((m.inertia_y_per_depth / exact_inertia - 1.0).abs() < 1e-12);
        // The trapezoid against an independent cell sum at d₀ = height/400 (cell error O(d₀)).
        let trapezoid = section(generate::girder_trapezoid_model());
        let (lo, hi) = trapezoid.bounds();
        let d0 = (hi[1] - lo[1]) / 400.0;
        let mut cells = Vec::new();
        let mut x = lo[0] + 0.37 * d0;
        while x < hi[0] {
            let mut z = lo[1] + 0.61 * d0;
            while z < hi[1] {
                if trapezoid.contains([x, z]) {
                    cells.push([x, z]);
                }
                z += d0;
            }
            x += d0;
        }
        let exact = trapezoid.mass_properties(2500.0);
        let sum = SectionMass::of_cells(&cells, d0, 2500.0);
        let size = hi[0] - lo[0];
        assert!((sum.mass_per_depth / exact.mass_per_depth - 1.0).abs() < 5e-3);
        assert!((sum.centre[0] - exact.centre[0]).abs() < 5e-3 * size);
        assert!((sum.centre[1] - exact.centre[1]).abs() < 5e-3 * size);
        assert!((sum.inertia_y_per_depth / exact.inertia_y_per_depth - 1.0).abs() < 5e-3);
    }
}
