//! The inflow buffer (issue #6; paper §5.2: "a section where 10 m/s is imposed continuously"):
//! the upstream boundary of a case. Its particles are the fluid particles inside the box
//! `inflow: {min, max}`; each step they move with the imposed velocity U e_x (predictor,
//! corrector and position update overridden). In the PPE they are fluid rows, so the pressure at
//! the buffer's exit is solved with the water downstream, except over the first kernel support
//! from the upstream end, where the rows are Dirichlet rows of the hydrostatic ρ₀ g (z_s − z),
//! z_s = bed + h_in: they stand for the storage upstream that the case does not model (the
//! hydrostatic inlet of Federico et al. 2012 and of DualSPHysics, Tafuni et al. 2018, confined
//! to the buffer's upstream end; ARCHITECTURE.md has the measurements behind the choice).
//! New layers are made by travelled distance: whenever the buffer has moved d₀ a copy of its
//! upstream-most lattice column is spawned at the upstream end, shifted by the distance
//! travelled beyond d₀, so the columns stay d₀ apart and the density uniform. A buffer particle
//! that passes the box's downstream end is ordinary fluid from the next step on.

use crate::config::model::Case;
use crate::voxelize::Lattice;
use crate::Vector;

#[derive(Debug, Clone, PartialEq)]
pub struct Buffer<const D: usize> {
    pub lo: Vector<D>,
    pub hi: Vector<D>,
    /// z_s = bed + h_in: the free surface of the inflow, where the hydrostatic pressure is 0.
    pub surface: f64,
    /// The imposed velocity U e_x.
    pub velocity: Vector<D>,
    /// ρ₀ |g_z| of the hydrostatic Dirichlet value.
    pub rho_g: f64,
    /// Rows of buffer particles upstream of this x are Dirichlet rows: min x + one support.
    pub dirichlet_end: f64,
    /// Lattice indices of the water in the box at the start (up to the depth).
    pub fill: Vec<[i64; 3]>,
    /// The upstream-most column of `fill`: the layer spawned each time the buffer moved d₀.
    pub layer: Vec<Vector<D>>,
    /// Its cross-section: particles × d₀^(D−1), to equal h_in (2D) or h_in × width (3D).
    pub section: f64,
    /// h_in (× the width in 3D): what `section` must be for the discharge to be U h_in.
    pub expected_section: f64,
}

impl<const D: usize> Buffer<D> {
    /// The buffer of `case` on `lattice`; `support` is the kernel's.
    pub fn from_case(
        case: &Case,
        lattice: &Lattice<D>,
        support: f64,
        rho0: f64,
        gravity: f64,
    ) -> Option<Self> {
        let inflow = case.inflow.as_ref()?;
        let v = |c: &[f64]| Vector::<D>::from_iterator(c.iter().copied());
        let (lo, hi) = (v(&inflow.min), v(&inflow.max));
        let z = D - 1;
        let surface = lo[z] + inflow.depth;
        let mut water_top = hi;
        water_top[z] = surface;
        let fill = lattice.points_in(&lo, &water_top);
        let first = fill.iter().map(|idx| idx[0]).min().unwrap_or(0);
        let layer: Vec<Vector<D>> = fill
            .iter()
            .filter(|idx| idx[0] == first)
            .map(|idx| lattice.point(idx))
            .collect();
        let d0 = lattice.d0;
        let width: f64 = (1..z).map(|k| hi[k] - lo[k]).product();
        Some(Buffer {
            lo,
            hi,
            surface,
            velocity: Vector::<D>::from_fn(|k, _| if k == 0 { inflow.velocity } else { 0.0 }),
            rho_g: rho0 * gravity,
            dirichlet_end: lo[0] + support,
            section: layer.len() as f64 * d0.powi(z as i32),
            expected_section: inflow.depth * width,
            fill,
            layer,
        })
    }

    /// Whether a particle at x is a buffer particle: inside the box, its downstream face open.
    pub fn contains(&self, x: &Vector<D>) -> bool {
        (0..D).all(|k| x[k] >= self.lo[k] && (x[k] < self.hi[k] || (k > 0 && x[k] == self.hi[k])))
    }

    /// The hydrostatic pressure ρ₀ g (z_s − z) at x, 0 above z_s (the surface lies d₀/2 above
    /// the top row, as for the free-surface rows of the PPE, `ppe::surface_pressure`).
    pub fn hydrostatic(&self, x: &Vector<D>) -> f64 {
        self.rho_g * (self.surface - x[D - 1]).max(0.0)
    }

    /// The Dirichlet value of the PPE row of a particle at x: the hydrostatic pressure in the
    /// buffer's first support from its upstream end, `None` elsewhere (fluid rows).
    pub fn dirichlet(&self, x: &Vector<D>) -> Option<f64> {
        (self.contains(x) && x[0] < self.dirichlet_end).then(|| self.hydrostatic(x))
    }

    /// The buffer's length along x over the support: at least 2, one support of Dirichlet rows
    /// and at least one of fluid rows, so that the water downstream never has a Dirichlet row in
    /// its support and no fluid row of the buffer misses the water upstream.
    pub fn supports_long(&self) -> f64 {
        (self.hi[0] - self.lo[0]) / (self.dirichlet_end - self.lo[0])
    }

    /// u* = U + Δt a for the buffer particles among `pos` (rⁿ), a = gravity and body force:
    /// the predicted velocity whose projection by the hydrostatic pressure (∇p/ρ₀ = a) is U.
    /// Imposing u* = U instead made the divergence of eq. 4 see a jump of Δt g between buffer
    /// and fluid at the exit, and the PPE answered with a pressure excess of ~ρ₀ g d₀ there that
    /// stopped and compressed the bottom row leaving the buffer until it sank through the bed
    /// (measured with Dirichlet rows over the whole buffer).
    pub fn impose(&self, pos: &[Vector<D>], accel: &Vector<D>, dt: f64, vel: &mut [Vector<D>]) {
        let u_star = self.velocity + accel * dt;
        for (x, u) in pos.iter().zip(vel.iter_mut()) {
            if self.contains(x) {
                *u = u_star;
            }
        }
    }

    /// u^{n+1} = U and r^{n+1} = rⁿ + U Δt for the buffer particles (undoing the corrector,
    /// shifting and the wall contact for them).
    pub fn carry(
        &self,
        pos: &[Vector<D>],
        dt: f64,
        pos_new: &mut [Vector<D>],
        vel_new: &mut [Vector<D>],
    ) {
        for (i, x) in pos.iter().enumerate() {
            if self.contains(x) {
                pos_new[i] = x + self.velocity * dt;
                vel_new[i] = self.velocity;
            }
        }
    }

    /// The positions of the layers due after the buffer moved a further `step` (U Δt), given
    /// the distance `travelled` since the last layer (updated): each layer is the upstream column
    /// shifted by what the buffer travelled after it was due.
    pub fn due_layers(&self, travelled: &mut f64, step: f64, d0: f64) -> Vec<Vector<D>> {
        *travelled += step;
        let mut out = Vec::new();
        while *travelled >= d0 {
            *travelled -= d0;
            let shift = Vector::<D>::from_fn(|k, _| if k == 0 { *travelled } else { 0.0 });
            out.extend(self.layer.iter().map(|x| x + shift));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn buffer() -> Buffer<2> {
        let text = "version: 1\ncase: c\ndimension: 2\nfluid:\n  regions:\n    - { min: [0, 0], max: [1, 0.2] }\n\
            resolution: {d0: 0.02}\nsimulate: {end_time: 1}\ndomain: {min: [-0.1, -0.1], max: [2, 1]}\n\
            inflow: {min: [0, 0], max: [0.1, 0.4], depth: 0.2, velocity: 0.5}\n";
        let case =
            crate::config::load_case_text(text, std::path::Path::new("c.yaml"), &[]).unwrap();
        let lattice = crate::scenario::lattice::<2>(&case);
        Buffer::from_case(&case, &lattice, 0.06, 1000.0, 9.81).unwrap()
    }

    #[test]
    fn the_layer_is_the_upstream_column_to_the_depth() {
        let b = buffer();
        assert_eq!(b.fill.len(), 5 * 10);
        assert_eq!(b.layer.len(), 10);
        assert!(b.layer.iter().all(|x| (x[0] - 0.01).abs() < 1e-12));
        assert!((b.section - b.expected_section).abs() < 1e-12);
        let p = b.dirichlet(&Vector::<2>::new(0.05, 0.19)).unwrap();
        assert!((p - 1000.0 * 9.81 * 0.01).abs() < 1e-9);
        assert_eq!(b.dirichlet(&Vector::<2>::new(0.07, 0.05)), None);
        assert!(b.contains(&Vector::<2>::new(0.07, 0.05)));
        assert!(!b.contains(&Vector::<2>::new(0.1, 0.05)));
    }

    #[test]
    fn layers_follow_the_travelled_distance() {
        let b = buffer();
        let mut s = 0.0;
        let mut made = 0;
        // 100 steps of 0.007 m: 0.7 m is 35 layers of 0.02 m, the remainder 0.
        for _ in 0..100 {
            let layers = b.due_layers(&mut s, 0.007, 0.02);
            for x in layers.iter() {
                assert!(x[0] >= 0.01 && x[0] < 0.01 + 0.007 + 1e-12);
            }
            made += layers.len();
        }
        assert_eq!(made, 34 * 10 + if s < 1e-9 { 10 } else { 0 });
        assert!(s < 0.02);
    }
}
