//! Unit tests of `src/profile.rs`.

use flexblade::profile::*;

#[test]
fn set_lincomb_is_the_sum_of_its_terms_and_overwrites_everything() {
    // Against the term-by-term sum, for counts around the four-term passes; the target starts NaN.
    let mats: Vec<ProfileMatrix> = (0..11)
        .map(|t| {
            let mut m = ProfileMatrix::beam_zeros(3);
            for i in 0..m.dim() {
                let (lo, hi) = m.row_range(i);
                for j in lo..hi {
                    m.add(i, j, ((i * 13 + j * 5 + t * 7) % 11) as f64 - 5.0);
                }
            }
            m
        })
        .collect();
    for count in [0, 1, 3, 4, 5, 8, 11] {
        let terms: Vec<(f64, &ProfileMatrix)> = mats[..count].iter().enumerate().map(|(t, m)| (0.5 + t as f64, m)).collect();
        let mut out = mats[0].clone();
        out.values_mut().iter_mut().for_each(|v| *v = f64::NAN);
        out.set_lincomb(&terms);
        for i in 0..out.dim() {
            let (lo, hi) = out.row_range(i);
            for j in lo..hi {
                let want: f64 = terms.iter().map(|(c, m)| c * m.get(i, j)).sum();
                assert!((out.get(i, j) - want).abs() <= 1e-12 * want.abs().max(1.0), "{count} terms at ({i}, {j}): {} vs {want}", out.get(i, j));
            }
        }
        // The one-pass sums (4 and 11 terms) are the passes of four's, bit for bit.
        if count > 0 {
            let mut passes = vec![f64::NAN; out.values().len()];
            for (g, group) in terms.chunks(4).enumerate() {
                let c = |k: usize| group.get(k).map_or(0.0, |t| t.0);
                let a = |k: usize| group.get(k).map_or(group[0].1.values(), |t| t.1.values());
                flexblade::profile::simd::lincomb4(&mut passes, [c(0), c(1), c(2), c(3)], [a(0), a(1), a(2), a(3)], g == 0);
            }
            assert_eq!(passes, out.values(), "{count} terms");
        }
    }
}

#[test]
fn kernels_agree_with_dense_algebra() {
    let mut a = ProfileMatrix::beam_zeros(3);
    let n = a.dim();
    for i in 0..n {
        let (lo, hi) = a.row_range(i);
        for j in lo..hi {
            a.add(i, j, (i * 31 + j * 7) as f64 % 5.0 - 2.0);
        }
    }
    let x: Vec<f64> = (0..n).map(|i| (i as f64).sin()).collect();
    let mut y = vec![1.0; n];
    a.mul_add(2.0, &x, &mut y);
    let d = a.to_dense();
    for i in 0..n {
        let s: f64 = (0..n).map(|j| d[(i, j)] * x[j]).sum();
        assert!((y[i] - (1.0 + 2.0 * s)).abs() < 1e-12);
    }
    let t = a.transpose();
    for i in 0..n {
        for j in 0..n {
            assert_eq!(t.get(i, j), a.get(j, i));
        }
    }
    let q: f64 = (0..n).map(|i| x[i] * (0..n).map(|j| d[(i, j)] * x[j]).sum::<f64>()).sum();
    assert!((a.quad(&x, &x) - q).abs() < 1e-12);
}
