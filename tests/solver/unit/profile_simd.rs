//! Unit tests of `src/profile.rs`' kernels (`profile::simd`): both compilations against plain sums.

use flexblade::profile::simd::*;

/// Both compilations against plain sums, on rows whose lengths cover every tail (0-3).
#[test]
fn both_compilations_agree_with_plain_sums() {
    // Rows in runs of five with equal columns (a block of four and a single), every tail length.
    for n in [11, 12, 15] {
        check(n);
    }
}

/// The dense kernels (products, transposed products and xᵀ A y) against plain sums, for every
/// n mod 4 and fewer than four rows left.
#[test]
fn dense_kernel_agrees_with_plain_sums() {
    for n in [1, 2, 3, 4, 5, 6, 7, 13, 15, 16, 17, 18, 20, 33, 35] {
        let vals: Vec<Vec<f64>> = (0..3).map(|t| (0..n * n).map(|k| ((k * 7 + t * 3) % 13) as f64 - 6.0).collect()).collect();
        let xs: Vec<Vec<f64>> = (0..3).map(|t| (0..n).map(|j| (j as f64 + t as f64).sin()).collect()).collect();
        let t = [(&vals[0][..], &xs[0][..]), (&vals[1][..], &xs[1][..]), (&vals[2][..], &xs[2][..])];
        let mut y = vec![1.0; n];
        if !dense_mul_add3(n, t, -2.0, &mut y) {
            return;
        }
        for i in 0..n {
            let want = 1.0 - 2.0 * (0..3).map(|k| (0..n).map(|j| vals[k][i * n + j] * xs[k][j]).sum::<f64>()).sum::<f64>();
            assert!((y[i] - want).abs() <= 1e-12 * want.abs().max(1.0), "n = {n}, row {i}: {} vs {want}", y[i]);
        }
        // The transposed products, by the column kernel up to n = 20 and the plain loop past it;
        // y past n untouched.
        let mut y = vec![1.0; n + 3];
        let mats: Vec<flexblade::profile::ProfileMatrix> =
            vals.iter().map(|v| flexblade::profile::ProfileMatrix::from_parts(n, vec![0; n], (0..=n).map(|i| i * n).collect(), v.clone())).collect();
        flexblade::profile::ProfileMatrix::mul_add3_transposed(-2.0, (&mats[0], &xs[0]), (&mats[1], &xs[1]), (&mats[2], &xs[2]), &mut y);
        for i in 0..n {
            let want = 1.0 - 2.0 * (0..3).map(|k| (0..n).map(|j| vals[k][j * n + i] * xs[k][j]).sum::<f64>()).sum::<f64>();
            assert!((y[i] - want).abs() <= 1e-12 * want.abs().max(1.0), "n = {n}, transposed row {i}: {} vs {want}", y[i]);
        }
        assert!(y[n..].iter().all(|v| *v == 1.0), "n = {n}: wrote past n");
        let q = dense_quad(n, &vals[1], &xs[0], &xs[2]).expect("the features, as above");
        let qs = dense_quads::<3>(n, [&vals[0], &vals[1], &vals[2]], &xs[0], &xs[2]).expect("the features");
        for (t, q) in [(1, q), (0, qs[0]), (1, qs[1]), (2, qs[2])] {
            let want: f64 = (0..n).map(|i| xs[0][i] * (0..n).map(|j| vals[t][i * n + j] * xs[2][j]).sum::<f64>()).sum();
            assert!((q - want).abs() <= 1e-12 * want.abs().max(1.0), "n = {n}, term {t}: quad {q} vs {want}");
        }
    }
}

fn check(n: usize) {
    let lo: Vec<usize> = (0..n).map(|i| i / 5).collect();
    let mut start = vec![0];
    for i in 0..n {
        start.push(start[i] + n - lo[i]);
    }
    let m = start[n];
    let vals: Vec<Vec<f64>> = (0..3).map(|t| (0..m).map(|k| ((k * 7 + t * 3) % 13) as f64 - 6.0).collect()).collect();
    let xs: Vec<Vec<f64>> = (0..3).map(|t| (0..n).map(|j| (j as f64 + t as f64).sin()).collect()).collect();
    let t = [(&vals[0][..], &xs[0][..]), (&vals[1][..], &xs[1][..]), (&vals[2][..], &xs[2][..])];
    let want: Vec<f64> = (0..n)
        .map(|i| 1.0 - 2.0 * (0..3).map(|k| (lo[i]..n).map(|j| vals[k][start[i] + j - lo[i]] * xs[k][j]).sum::<f64>()).sum::<f64>())
        .collect();
    let c = [0.5, -1.5, 2.0, 3.0];
    let want_lin: Vec<f64> = (0..m).map(|k| 1.0 + c[0] * vals[0][k] + c[1] * vals[1][k] + c[2] * vals[2][k] + c[3] * vals[0][k]).collect();
    let mut runs: Vec<(Vec<f64>, Vec<f64>)> = Vec::new();
    let mut y = vec![1.0; n];
    row_products_imp::<false, _>(n, &lo, &start, t, 3, &mut |i, v| y[i] += -2.0 * v);
    let mut v = vec![1.0; m];
    lincomb4_imp::<false>(&mut v, c, [&vals[0], &vals[1], &vals[2], &vals[0]], false);
    runs.push((y, v));
    #[cfg(target_arch = "x86_64")]
    if avx2_fma() {
        let mut y = vec![1.0; n];
        // SAFETY: the CPU has the features.
        unsafe { row_products_avx(n, &lo, &start, t, 3, &mut |i, v| y[i] += -2.0 * v) };
        let mut v = vec![1.0; m];
        unsafe { lincomb4_avx(&mut v, c, [&vals[0], &vals[1], &vals[2], &vals[0]], false) };
        runs.push((y, v));
    }
    // The forms xᵀ A_t y on this profile, both compilations, against plain sums.
    let want_q: Vec<f64> = (0..3).map(|k| (0..n).map(|i| xs[0][i] * (lo[i]..n).map(|j| vals[k][start[i] + j - lo[i]] * xs[2][j]).sum::<f64>()).sum()).collect();
    let mut forms = vec![band_quads_imp::<false, 3>(n, &lo, &start, [&vals[0], &vals[1], &vals[2]], &xs[0], &xs[2]), band_quads::<3>(n, &lo, &start, [&vals[0], &vals[1], &vals[2]], &xs[0], &xs[2])];
    forms.push([want_q[0], band_quads::<1>(n, &lo, &start, [&vals[1]], &xs[0], &xs[2])[0], want_q[2]]);
    forms.push([want_q[0], want_q[1], band_quads_imp::<false, 1>(n, &lo, &start, [&vals[2]], &xs[0], &xs[2])[0]]);
    for q in &forms {
        for (a, b) in q.iter().zip(&want_q) {
            assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "n = {n}: form {a} vs {b}");
        }
    }
    for (y, v) in &runs {
        for (a, b) in y.iter().zip(&want) {
            assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "{a} vs {b}");
        }
        for (a, b) in v.iter().zip(&want_lin) {
            assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "{a} vs {b}");
        }
    }
}
