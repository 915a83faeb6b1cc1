//! Unit tests of `src/beam/element.rs`.

use flexblade::beam::element::*;
use nalgebra::SVector;

fn sec() -> Section {
    Section { mu: 100.0, ea: 1e9, ei1: 3e7, ei2: 1e7, gk: 2e6, twist: 0.3, rho_ip: 5.0 }
}

#[test]
fn rigid_motion_has_zero_strain_energy() {
    // Nodal values of a small rigid motion u = a + b × x, φ = b, at x = (0,0,0) and (0,0,l).
    let l = 2.0;
    let k = elastic_stiffness(&sec(), l);
    let (a, b) = ([0.1, -0.2, 0.3], [0.01, 0.02, -0.03]);
    let mut y = SVector::<f64, 12>::zeros();
    for (node, x3) in [(0usize, 0.0), (1, l)] {
        let x = [0.0, 0.0, x3];
        let cross = [b[1] * x[2] - b[2] * x[1], b[2] * x[0] - b[0] * x[2], b[0] * x[1] - b[1] * x[0]];
        for i in 0..3 {
            y[6 * node + i] = a[i] + cross[i];
            y[6 * node + 3 + i] = b[i];
        }
    }
    let e = 0.5 * (y.transpose() * k * y)[0];
    assert!(e.abs() < 1e-9 * k.norm() * y.norm_squared(), "rigid-body strain energy {e}");
}

#[test]
fn rotations_are_compatible_with_the_displacement_field() {
    // P(ξ) must be the derivative of N's transverse rows: φ2 = du1/dx3, φ1 = −du2/dx3 (finite difference).
    let l = 3.0;
    let h = 1e-6;
    for xi in [0.0, 0.3, 1.0] {
        let p = rotation_matrix(xi, l);
        let x0 = (xi - h).max(0.0);
        let x1 = (xi + h).min(1.0);
        let dn = (shape_matrix(x1, l) - shape_matrix(x0, l)) / ((x1 - x0) * l);
        for c in 0..12 {
            // One-sided differences at the ends are O(h l |N''|) ≈ 1e-5 accurate.
            assert!((p[(1, c)] - dn[(0, c)]).abs() < 1e-4);
            assert!((p[(0, c)] + dn[(1, c)]).abs() < 1e-4);
        }
    }
}
