//! Unit tests of `src/substructure.rs`.

use flexblade::substructure::*;
use flexblade::beam::table::BladeTable;
use nalgebra::Vector3;
use flexblade::beam::element::{self, GAUSS5};

/// ½ ∫ μ |v|² and ∫ μ x × v by Gauss quadrature over the elements, straight from Eq. 5.
fn by_quadrature(b: &Substructure, t: &BladeTable, vc: &Vector3<f64>, w: &Vector3<f64>, y: &[f64], yd: &[f64]) -> (f64, Vector3<f64>) {
    let le = b.mesh.le;
    let (mut e, mut h) = (0.0, Vector3::zeros());
    for el in 0..b.mesh.elements {
        let mu = t.section_at(b.root_radius + (el as f64 + 0.5) * le).mu;
        for &(xi, wt) in &GAUSS5 {
            let n = element::shape_matrix(xi, le);
            let (mut u, mut ud) = (Vector3::zeros(), Vector3::zeros());
            for r in 0..3 {
                for c in 0..12 {
                    u[r] += n[(r, c)] * y[6 * el + c];
                    ud[r] += n[(r, c)] * yd[6 * el + c];
                }
            }
            let x = Vector3::new(0.0, 0.0, (el as f64 + xi) * le) + u;
            let v = vc + w.cross(&x) + ud;
            e += 0.5 * mu * v.norm_squared() * wt * le;
            h += x.cross(&v) * (mu * wt * le);
        }
    }
    (e, h)
}

#[test]
fn energy_and_momentum_from_the_invariants_match_quadrature() {
    // The quadrature has no torsional inertia, so its part (ω3, φ̇3 and M's φ3 block) is taken off.
    let t = BladeTable::paper();
    let b = Substructure::fe(&t, 22.4, 10, 2.24, 0.0, 0.0, 0.0);
    let n = b.n;
    let y: Vec<f64> = (0..n).map(|i| 0.01 * ((i * 7 % 11) as f64 - 5.0)).collect();
    let yd: Vec<f64> = (0..n).map(|i| 0.1 * ((i * 5 % 13) as f64 - 6.0)).collect();
    let (vc, w) = (Vector3::new(1.0, -2.0, 0.5), Vector3::new(1.6, 0.2, -0.1));
    let tors = 0.5 * (w[2] * w[2] * b.tors_total + 2.0 * w[2] * dot(&b.tors, &yd));
    let mut tm = b.mass.clone();
    tm.set_lincomb(&[(1.0, &b.mass), (-1.0, &b.s_diag[0]), (-1.0, &b.s_diag[1]), (-1.0, &b.s_diag[2])]);
    let tors = tors + 0.5 * tm.quad(&yd, &yd);
    let (e_q, h_q) = by_quadrature(&b, &t, &vc, &w, &y, &yd);
    let e = b.kinetic_energy(&vc, &w, &b.moments(&y, &yd)) - tors;
    assert!((e - e_q).abs() < 1e-10 * e_q, "{e} against {e_q}");
    let (_, h) = b.momenta(&vc, &w, &b.moments(&y, &yd));
    let h = h - Vector3::new(0.0, 0.0, b.tors_total * w[2] + dot(&b.tors, &yd));
    assert!((h - h_q).norm() < 1e-10 * h_q.norm(), "{h:?} against {h_q:?}");
}
