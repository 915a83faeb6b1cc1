//! Unit tests of `src/dense.rs`.

use flexblade::dense::*;
use faer::Mat;

/// `add_transpose_mul8` against plain sums for 1 to 8 rows (ld 4 and 8) and column counts with every
/// tail of the four-column blocks, adding into what out holds.
#[test]
fn transpose_product_agrees_with_plain_sums() {
    for rows in 1..=8 {
        for cols in [1, 3, 4, 5, 15, 18, 66] {
            let a = Mat::from_fn(rows, cols, |i, j| ((i * 31 + j * 17) as f64 * 0.37).sin());
            let p = PaddedMat::from_faer(a.as_ref());
            let c: Vec<f64> = (0..rows).map(|i| (i as f64 * 0.7).cos()).collect();
            let mut out: Vec<f64> = (0..cols).map(|j| j as f64).collect();
            p.add_transpose_mul8(&c, &mut out);
            for j in 0..cols {
                let want = j as f64 + (0..rows).map(|i| c[i] * a[(i, j)]).sum::<f64>();
                assert!((out[j] - want).abs() <= 1e-14 * rows as f64, "{rows} x {cols}, column {j}: {} vs {want}", out[j]);
            }
        }
    }
}

/// Against faer's product, for row counts around the register blocks (every remainder of 4 and
/// every block of 1 to 6 registers for two and three columns) and both compilations.
#[test]
fn agrees_with_faer() {
    for (rows, cols) in [(1, 1), (4, 3), (7, 5), (10, 6), (15, 66), (18, 66), (66, 15), (66, 18), (13, 7), (25, 2), (44, 44), (47, 44), (48, 5), (70, 9), (96, 3), (141, 4)] {
        let a = Mat::from_fn(rows, cols, |i, j| ((i * 31 + j * 17) as f64 * 0.37).sin());
        let x = Mat::from_fn(cols, 3, |i, c| ((i * 7 + c * 5) as f64 * 0.21).cos());
        let want = &a * &x;
        let p = PaddedMat::from_faer(a.as_ref());
        let cols3: [Vec<f64>; 3] = std::array::from_fn(|c| (0..cols).map(|i| x[(i, c)]).collect());
        let check = |out: &[f64], c_count: usize| {
            for c in 0..c_count {
                for i in 0..p.ld() {
                    let w = if i < rows { want[(i, c)] } else { 0.0 };
                    assert!((out[c * p.ld() + i] - w).abs() <= 1e-13 * cols as f64, "{rows} x {cols}, ({i}, {c}): {} vs {w}", out[c * p.ld() + i]);
                }
            }
        };
        let mut out = vec![f64::NAN; 3 * p.ld()];
        p.mul_cols([&cols3[0], &cols3[1], &cols3[2]], &mut out);
        check(&out, 3);
        let mut out = vec![f64::NAN; 2 * p.ld()];
        p.mul_cols([&cols3[0], &cols3[1]], &mut out);
        check(&out, 2);
        let mut out = vec![f64::NAN; 3 * p.ld()];
        flexblade::dense::mul_cols_imp::<false, 3>(p.values(), p.ld(), [&cols3[0], &cols3[1], &cols3[2]], &mut out);
        check(&out, 3);
        // One column, the stride-padded layout `gemv` reads.
        let mut out = vec![f64::NAN; p.ld()];
        gemv(p.values(), p.ld(), &cols3[1], &mut out);
        for i in 0..p.ld() {
            let w = if i < rows { want[(i, 1)] } else { 0.0 };
            assert!((out[i] - w).abs() <= 1e-13 * cols as f64, "gemv {rows} x {cols}, row {i}: {} vs {w}", out[i]);
        }
    }
}
