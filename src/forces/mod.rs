//! Forces on every solid of a case (issue 5, DESIGN §2): the fluid–wall pair forces of its
//! wall particles (pressure and viscous parts, with the moment about the solid's centre) and,
//! as the cross-check, the surface integral of the pressure at the solid's surface.

mod centre;
mod surface;

pub use centre::centre;
pub use surface::{face_pressure_mean, SurfaceIntegral};

use crate::isph::WallForce;
use crate::Vector;

/// Both evaluations for one solid; 2D values are per unit width.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyForce<const D: usize> {
    /// Pair forces: symmetric pressure pairs over the corrector's neighbours, Morris viscous
    /// pairs (isph::wall_forces).
    pub pair: WallForce<D>,
    /// −∮ p n dA at the surface (pressure only), and its moment about the centre.
    pub surface: Vector<D>,
    pub surface_moment: [f64; 3],
}
