//! Unit tests of `src/linsolve.rs`.

use flexblade::linsolve::*;

/// The dense and the sparse route solve K̂ x = b: the residual |K̂ x − b| is at round-off (1e-12 of
/// |b|) for a nonsymmetric matrix that needs pivoting (zero diagonal in the border, as K̂'s has).
#[test]
fn solve_solves() {
    for n in [44usize, 80] {
        let order: Vec<(usize, usize)> = (0..n).flat_map(|i| (0..n).map(move |j| (i, j))).filter(|&(i, j)| n <= 64 || i.abs_diff(j) <= 3).collect();
        let val = |i: usize, j: usize| if i == j && i + 4 < n { 5.0 + (i as f64).sin() } else if i == j { 0.0 } else { ((3 * i + 7 * j) as f64 * 0.37).sin() };
        let mut k = SparseKkt::new(n, &order).unwrap();
        assert_eq!(k.is_dense(), n <= 64);
        k.begin();
        for &(i, j) in &order {
            k.add(val(i, j));
        }
        k.factorize().unwrap();
        let b: Vec<f64> = (0..n).map(|i| (i as f64 * 0.9).cos()).collect();
        let mut x = b.clone();
        k.solve(&mut x);
        for i in 0..n {
            let kx: f64 = order.iter().filter(|&&(r, _)| r == i).map(|&(r, c)| val(r, c) * x[c]).sum();
            assert!((kx - b[i]).abs() <= 1e-12, "n = {n}, row {i}: {kx} vs {}", b[i]);
        }
    }
}

/// `solve_tail` against `solve`, dense (n <= 64) and sparse (a banded n = 80), for a right-hand
/// side zero in its first entries.
#[test]
fn solve_tail_equals_solve() {
    for n in [12usize, 80] {
        let order: Vec<(usize, usize)> = (0..n).flat_map(|i| (i.saturating_sub(2)..(i + 3).min(n)).map(move |j| (i, j))).collect();
        let mut k = SparseKkt::new(n, &order).unwrap();
        assert_eq!(k.is_dense(), n <= 64);
        k.begin();
        for &(i, j) in &order {
            k.add(if i == j { 6.0 + i as f64 * 0.1 } else { -1.0 + 0.05 * (i as f64 - j as f64) });
        }
        k.factorize().unwrap();
        let head = n - 5;
        let b: Vec<f64> = (0..n).map(|i| if i < head { 0.0 } else { (i as f64).cos() }).collect();
        let (mut x1, mut x2) = (b.clone(), b.clone());
        k.solve(&mut x1);
        k.solve_tail(&mut x2, head);
        for (a, c) in x1.iter().zip(&x2) {
            assert!((a - c).abs() <= 1e-14 * a.abs().max(1.0), "n = {n}: {a} vs {c}");
        }
    }
}
