//! Unit tests of `src/cms/nodal.rs`.

use flexblade::cms::nodal::*;
use flexblade::cms::Basis;
use nalgebra::Vector3;
use faer::Mat;
use faer::linalg::solvers::Solve;

fn basis(a: Mat<f64>, projector: Mat<f64>) -> Basis {
    Basis { a, projector, boundary: Vec::new(), kept: Vec::new(), interior: 0, auto: None, joined_deficient: Vec::new() }
}

/// `shift` against P (A w − ρ) through the nodes, for a left inverse P of an A that holds the
/// six rigid motions (1e-12 of the values' size); a P with P A ≠ I is not taken for exact.
#[test]
fn shift_is_the_projected_rigid_shift() {
    let nodes = 6;
    let (nf, n) = (6 * nodes, 10);
    let node_s3: Vec<f64> = (0..nodes).map(|j| 1.7 * j as f64).collect();
    let val = |i: usize, j: usize| ((i * i * 7 + j * j * 13 + i * j * 5) % 23) as f64 / 23.0 - 0.5;
    // The first six columns the linearized rigid motions, the others arbitrary.
    let rigid = |i: usize, c: usize| -> f64 {
        let (j, d) = (i / 6, i % 6);
        let s3 = node_s3[j];
        match (c, d) {
            (0..=2, d) if d == c => 1.0,
            (3, 1) => -s3,
            (4, 0) => s3,
            (3..=5, d) if d == c => 1.0,
            _ => 0.0,
        }
    };
    let a = Mat::from_fn(nf, n, |i, c| if c < 6 { rigid(i, c) } else { val(i, c) });
    let left = (a.transpose() * &a).full_piv_lu().solve(a.transpose());
    // One refinement, P + (I − P A) P, so that P A = I to round-off however AᵀA is conditioned.
    let left = &left + (Mat::<f64>::identity(n, n) - &left * &a) * &left;
    let route = NodalRoute::new(&basis(a.clone(), left.clone()), &node_s3);
    assert!(route.shifts_exactly());
    let (shift, dtheta) = (Vector3::new(1e-2, -2e-2, 3e-3), Vector3::new(2e-3, -1e-3, 4e-3));
    let w: Vec<f64> = (0..n).map(|i| 0.1 * val(i, 3)).collect();
    let y: Vec<f64> = (0..nf).map(|i| (0..n).map(|c| a[(i, c)] * w[c]).sum()).collect();
    let rho: Vec<f64> = (0..nf).map(|i| (0..3).map(|c| shift[c] * rigid(i, c) + dtheta[c] * rigid(i, 3 + c)).sum()).collect();
    let want: Vec<f64> = (0..n).map(|r| (0..nf).map(|i| left[(r, i)] * (y[i] - rho[i])).sum()).collect();
    let mut z = w.clone();
    route.shift(&shift, &dtheta, &mut z);
    let scale = want.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    for (g, w) in z.iter().zip(&want) {
        assert!((g - w).abs() <= 1e-12 * scale, "{g} vs {w}");
    }
    let general = Mat::from_fn(n, nf, |i, j| 0.1 * val(j, i + 3));
    assert!(!NodalRoute::new(&basis(a, general), &node_s3).shifts_exactly());
}
