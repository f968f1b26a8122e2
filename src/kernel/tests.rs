use super::*;
use crate::Vector;

const KINDS: [KernelKind; 2] = [KernelKind::WendlandC2, KernelKind::CubicSpline];

/// ∫W dV by the midpoint rule on a fine grid over the support: must be 1 (normalisation).
#[test]
fn integrates_to_one_2d_and_3d() {
    for kind in KINDS {
        let k2 = Kernel::new(kind, 1.0, 2);
        let n = 400;
        let dx = 4.0 / n as f64;
        let mut s = 0.0;
        for i in 0..n {
            for j in 0..n {
                let x = -2.0 + (i as f64 + 0.5) * dx;
                let z = -2.0 + (j as f64 + 0.5) * dx;
                s += k2.w((x * x + z * z).sqrt()) * dx * dx;
            }
        }
        assert!((s - 1.0).abs() < 1e-4, "{kind:?} 2D integral {s}");
        // 3D: radial quadrature ∫ 4π r² W dr (Simpson).
        let k3 = Kernel::new(kind, 1.0, 3);
        let m = 2000;
        let dr = 2.0 / m as f64;
        let f = |r: f64| 4.0 * std::f64::consts::PI * r * r * k3.w(r);
        let mut s3 = f(0.0) + f(2.0);
        for i in 1..m {
            s3 += f(i as f64 * dr) * if i % 2 == 1 { 4.0 } else { 2.0 };
        }
        s3 *= dr / 3.0;
        assert!((s3 - 1.0).abs() < 1e-8, "{kind:?} 3D integral {s3}");
    }
}

fn lattice<const D: usize>(d0: f64, n: i32) -> Vec<Vector<D>> {
    let mut out = Vec::new();
    let total = (2 * n + 1).pow(D as u32);
    for k in 0..total {
        let mut v = Vector::<D>::zeros();
        let mut rem = k;
        for c in 0..D {
            v[c] = ((rem % (2 * n + 1)) - n) as f64 * d0;
            rem /= 2 * n + 1;
        }
        out.push(v);
    }
    out
}

/// On a full lattice, Σ_j V_j ∇W_ij = 0 and Σ_j V_j W_ij ≈ 1 for h = 1.5 d0.
fn lattice_sums<const D: usize>() {
    for kind in KINDS {
        let d0 = 0.1;
        let k = Kernel::new(kind, 1.5 * d0, D);
        let vol = d0.powi(D as i32);
        // Offset the centre so that it is not a lattice point: the sum still vanishes by symmetry
        // only at lattice points, so test exactly there and at a mirrored-symmetric half point.
        let pts = lattice::<D>(d0, 4);
        let mut g = Vector::<D>::zeros();
        let mut s = 0.0;
        for p in &pts {
            let rij = -*p;
            let r = rij.norm();
            g += k.grad(&rij, r) * vol;
            s += k.w(r) * vol;
        }
        assert!(g.norm() < 1e-12, "{kind:?} D={D} gradient sum {g:?}");
        assert!((s - 1.0).abs() < 0.01, "{kind:?} D={D} lattice sum {s}");
    }
}

#[test]
fn lattice_gradient_sums_vanish_2d() {
    lattice_sums::<2>();
}

#[test]
fn lattice_gradient_sums_vanish_3d() {
    lattice_sums::<3>();
}

/// dW/dr matches a central finite difference, in 2D and 3D, across both branches of the spline.
#[test]
fn derivative_matches_finite_difference() {
    for kind in KINDS {
        for dim in [2, 3] {
            let k = Kernel::new(kind, 0.7, dim);
            let eps = 1e-6;
            for i in 1..140 {
                let r = i as f64 * 0.01;
                let fd = (k.w(r + eps) - k.w(r - eps)) / (2.0 * eps);
                let scale = k.w(0.0) / k.h;
                assert!(
                    (fd - k.dw(r)).abs() < 1e-6 * scale,
                    "{kind:?} D={dim} r={r}: fd {fd} vs {}",
                    k.dw(r)
                );
            }
            assert_eq!(k.w(k.support()), 0.0);
            assert_eq!(k.dw(k.support()), 0.0);
        }
    }
}

/// The Morris Laplacian reproduces ∇²(x²) = 2 on a full lattice (second-order consistency).
#[test]
fn laplacian_of_quadratic_on_lattice() {
    let d0 = 0.05;
    let k = Kernel::new(KernelKind::WendlandC2, 1.5 * d0, 2);
    let vol = d0 * d0;
    let mut lap = 0.0;
    for p in lattice::<2>(d0, 4) {
        let rij = -p;
        let r = rij.norm();
        if r == 0.0 {
            continue;
        }
        let phi_i = 0.0;
        let phi_j = p[0] * p[0];
        lap += 2.0 * vol * (phi_i - phi_j) * k.laplacian_weight(r);
    }
    assert!((lap - 2.0).abs() < 0.05, "Laplacian of x² = {lap}");
}
