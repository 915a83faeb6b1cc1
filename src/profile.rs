//! Square matrices stored by rows, each row a contiguous run of columns (a profile or variable band).
//!
//! FE substructure matrices are block-tridiagonal (node k couples to k−1, k, k+1), so a row holds at
//! most 18 entries; a reduced substructure's matrices are full rows. One type serves both, so that
//! every kernel below costs O(stored entries) and allocates nothing. Matrices built on the same
//! pattern (`same_pattern`) combine entry by entry.

use faer::Mat;
use crate::substructure::dot;

#[derive(Debug, Clone, PartialEq)]
pub struct ProfileMatrix {
    n: usize,
    /// First stored column of each row.
    lo: Vec<usize>,
    /// Offset of each row's first entry in `val`; `start[n]` is the entry count.
    start: Vec<usize>,
    val: Vec<f64>,
}

impl ProfileMatrix {
    /// Zero matrix whose row i stores columns lo[i]..hi[i].
    pub fn zeros(lo: Vec<usize>, hi: &[usize]) -> Self {
        let n = lo.len();
        assert_eq!(hi.len(), n);
        let mut start = Vec::with_capacity(n + 1);
        let mut acc = 0;
        start.push(0);
        for i in 0..n {
            assert!(lo[i] <= hi[i] && hi[i] <= n);
            acc += hi[i] - lo[i];
            start.push(acc);
        }
        ProfileMatrix { n, lo, start, val: vec![0.0; acc] }
    }

    /// Zero matrix with every row full.
    pub fn dense_zeros(n: usize) -> Self {
        ProfileMatrix::zeros(vec![0; n], &vec![n; n])
    }

    /// Zero matrix with the block-tridiagonal pattern of a beam with `nodes` nodes of 6 DOF.
    pub fn beam_zeros(nodes: usize) -> Self {
        let n = 6 * nodes;
        let lo: Vec<usize> = (0..n).map(|i| 6 * (i / 6).saturating_sub(1)).collect();
        let hi: Vec<usize> = (0..n).map(|i| (6 * (i / 6 + 2)).min(n)).collect();
        ProfileMatrix::zeros(lo, &hi)
    }

    /// Copies a dense faer matrix into a full pattern.
    pub fn from_dense(a: &Mat<f64>) -> Self {
        let n = a.nrows();
        let mut m = ProfileMatrix::dense_zeros(n);
        for i in 0..n {
            for j in 0..n {
                m.val[i * n + j] = a[(i, j)];
            }
        }
        m
    }

    pub fn dim(&self) -> usize {
        self.n
    }

    /// Stored columns of row i.
    #[inline]
    pub fn row_range(&self, i: usize) -> (usize, usize) {
        (self.lo[i], self.lo[i] + self.start[i + 1] - self.start[i])
    }

    #[inline]
    pub fn row(&self, i: usize) -> &[f64] {
        &self.val[self.start[i]..self.start[i + 1]]
    }

    pub fn get(&self, i: usize, j: usize) -> f64 {
        let (a, b) = self.row_range(i);
        if j >= a && j < b { self.val[self.start[i] + j - a] } else { 0.0 }
    }

    /// Adds v at (i, j).
    ///
    /// # Panics
    /// If (i, j) is outside the pattern.
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        let (a, b) = self.row_range(i);
        assert!(j >= a && j < b, "entry ({i}, {j}) outside the pattern");
        self.val[self.start[i] + j - a] += v;
    }

    /// Adds a dense k × k block at (offset, offset).
    pub fn add_block<const K: usize>(&mut self, offset: usize, block: &nalgebra::SMatrix<f64, K, K>) {
        for i in 0..K {
            for j in 0..K {
                let v = block[(i, j)];
                if v != 0.0 {
                    self.add(offset + i, offset + j, v);
                }
            }
        }
    }

    pub fn same_pattern(&self, other: &Self) -> bool {
        self.n == other.n && self.lo == other.lo && self.start == other.start
    }

    /// self = Σ c_k A_k, all on the same pattern.
    pub fn set_lincomb(&mut self, terms: &[(f64, &ProfileMatrix)]) {
        // Four terms per pass over the values: the passes, not the arithmetic, cost (11 terms for K
        // of a frame, callgrind: one pass per term was 13 % of the reduced Section 5 step).
        debug_assert!(terms.iter().all(|(_, a)| self.same_pattern(a)));
        let mut first = true;
        for group in terms.chunks(4) {
            let c = |k: usize| group.get(k).map_or(0.0, |t| t.0);
            let a = |k: usize| group.get(k).map_or(&group[0].1.val[..], |t| &t.1.val[..]);
            let (c0, c1, c2, c3) = (c(0), c(1), c(2), c(3));
            let (a0, a1, a2, a3) = (a(0), a(1), a(2), a(3));
            let it = self.val.iter_mut().zip(a0).zip(a1).zip(a2).zip(a3);
            if first {
                it.for_each(|((((v, x0), x1), x2), x3)| *v = c0 * x0 + c1 * x1 + c2 * x2 + c3 * x3);
            } else {
                it.for_each(|((((v, x0), x1), x2), x3)| *v += c0 * x0 + c1 * x1 + c2 * x2 + c3 * x3);
            }
            first = false;
        }
        if first {
            self.val.iter_mut().for_each(|v| *v = 0.0);
        }
    }

    /// self += c A on the same pattern.
    pub fn axpy(&mut self, c: f64, a: &ProfileMatrix) {
        debug_assert!(self.same_pattern(a));
        for (v, x) in self.val.iter_mut().zip(&a.val) {
            *v += c * x;
        }
    }

    /// y += c · A x.
    pub fn mul_add(&self, c: f64, x: &[f64], y: &mut [f64]) {
        for i in 0..self.n {
            let (a, b) = self.row_range(i);
            y[i] += c * dot(self.row(i), &x[a..b]);
        }
    }

    /// xᵀ A y.
    pub fn quad(&self, x: &[f64], y: &[f64]) -> f64 {
        let mut acc = 0.0;
        for i in 0..self.n {
            let (a, b) = self.row_range(i);
            acc += x[i] * dot(self.row(i), &y[a..b]);
        }
        acc
    }

    /// The transpose on the same pattern.
    ///
    /// # Panics
    /// If the pattern is not symmetric.
    pub fn transpose(&self) -> ProfileMatrix {
        let mut t = self.clone();
        for i in 0..self.n {
            let (a, b) = self.row_range(i);
            for j in a..b {
                let (c, d) = t.row_range(j);
                assert!(i >= c && i < d, "pattern is not symmetric");
                t.val[t.start[j] + i - c] = self.val[self.start[i] + j - a];
            }
        }
        t
    }

    pub fn to_dense(&self) -> Mat<f64> {
        Mat::from_fn(self.n, self.n, |i, j| self.get(i, j))
    }

    /// Largest entry magnitude.
    pub fn max_abs(&self) -> f64 {
        self.val.iter().fold(0.0, |m, v| m.max(v.abs()))
    }

    /// Calls f(i, j, value) for every stored entry.
    pub fn for_each(&self, mut f: impl FnMut(usize, usize, f64)) {
        for i in 0..self.n {
            let (a, _) = self.row_range(i);
            for (k, v) in self.row(i).iter().enumerate() {
                f(i, a + k, *v);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
            out.val.iter_mut().for_each(|v| *v = f64::NAN);
            out.set_lincomb(&terms);
            for i in 0..out.dim() {
                let (lo, hi) = out.row_range(i);
                for j in lo..hi {
                    let want: f64 = terms.iter().map(|(c, m)| c * m.get(i, j)).sum();
                    assert!((out.get(i, j) - want).abs() <= 1e-12 * want.abs().max(1.0), "{count} terms at ({i}, {j}): {} vs {want}", out.get(i, j));
                }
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
}
