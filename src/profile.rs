//! Square matrices stored by rows, each row a contiguous run of columns (a profile or variable band).
//!
//! FE substructure matrices are block-tridiagonal (node k couples to k−1, k, k+1), so a row holds at
//! most 18 entries; a reduced substructure's matrices are full rows. One type serves both, so that
//! every kernel below costs O(stored entries) and allocates nothing. Matrices built on the same
//! pattern (`same_pattern`) combine entry by entry.

use faer::Mat;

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
    /// From its parts: `lo[i]` the first stored column of row i, `start[i]` the offset of its first
    /// entry in `val` (`start[n]` the entry count).
    #[doc(hidden)]
    pub fn from_parts(n: usize, lo: Vec<usize>, start: Vec<usize>, val: Vec<f64>) -> Self {
        assert!(lo.len() == n && start.len() == n + 1 && val.len() == start[n], "profile parts of inconsistent sizes");
        ProfileMatrix { n, lo, start, val }
    }

    /// The stored values, row by row.
    pub fn values(&self) -> &[f64] {
        &self.val
    }

    /// The stored values, to be written in place.
    pub fn values_mut(&mut self) -> &mut [f64] {
        &mut self.val
    }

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
        debug_assert!(terms.iter().all(|(_, a)| self.same_pattern(a)));
        let n = self.val.len();
        // One pass over the entries for the frame matrices' term counts (C: 4, K: 11), the terms summed
        // in registers in the order the passes of four would take them (the same sums, bit for bit).
        macro_rules! one_pass {
            ($t:literal) => {{
                let c: [f64; $t] = std::array::from_fn(|k| terms[k].0);
                let a: [&[f64]; $t] = std::array::from_fn(|k| &terms[k].1.val[..n]);
                return simd::lincomb(&mut self.val, c, a);
            }};
        }
        match terms.len() {
            4 => one_pass!(4),
            11 => one_pass!(11),
            _ => {}
        }
        let mut first = true;
        for group in terms.chunks(4) {
            let c = |k: usize| group.get(k).map_or(0.0, |t| t.0);
            let a = |k: usize| group.get(k).map_or(&group[0].1.val[..n], |t| &t.1.val[..n]);
            simd::lincomb4(&mut self.val, [c(0), c(1), c(2), c(3)], [a(0), a(1), a(2), a(3)], first);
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
        simd::mul_add3(self.n, &self.lo, &self.start, [(&self.val, x), (&self.val, x), (&self.val, x)], 1, c, y);
    }

    /// y += c · (A x + B u) for A, B on this pattern (one pass over the rows).
    pub fn mul_add2(c: f64, a: (&ProfileMatrix, &[f64]), b: (&ProfileMatrix, &[f64]), y: &mut [f64]) {
        debug_assert!(a.0.same_pattern(b.0));
        let m = a.0;
        simd::mul_add3(m.n, &m.lo, &m.start, [(&a.0.val, a.1), (&b.0.val, b.1), (&b.0.val, b.1)], 2, c, y);
    }

    /// y += c · (A x + B u + C v) for A, B, C on this pattern (one pass over the rows).
    pub fn mul_add3(c: f64, a: (&ProfileMatrix, &[f64]), b: (&ProfileMatrix, &[f64]), d: (&ProfileMatrix, &[f64]), y: &mut [f64]) {
        debug_assert!(a.0.same_pattern(b.0) && a.0.same_pattern(d.0));
        let m = a.0;
        let t = [(&a.0.val[..], a.1), (&b.0.val[..], b.1), (&d.0.val[..], d.1)];
        if m.is_full() && simd::dense_mul_add3(m.n, t, c, y) {
            return;
        }
        simd::mul_add3(m.n, &m.lo, &m.start, t, 3, c, y);
    }

    /// Every row stores every column (a reduced body's matrices).
    fn is_full(&self) -> bool {
        self.val.len() == self.n * self.n
    }

    /// xᵀ A_t y for three matrices at once (one pass over x and y when all three are full).
    pub fn quads3(a: [&ProfileMatrix; 3], x: &[f64], y: &[f64]) -> [f64; 3] {
        if a.iter().all(|m| m.is_full() && m.n == a[0].n) {
            if let Some(q) = simd::dense_quads::<3>(a[0].n, a.map(|m| &m.val[..]), x, y) {
                return q;
            }
        }
        if a[1].same_pattern(a[0]) && a[2].same_pattern(a[0]) {
            let m = a[0];
            return simd::band_quads::<3>(m.n, &m.lo, &m.start, a.map(|m| &m.val[..]), x, y);
        }
        a.map(|m| m.quad(x, y))
    }

    /// xᵀ A y.
    pub fn quad(&self, x: &[f64], y: &[f64]) -> f64 {
        if self.is_full() {
            if let Some(q) = simd::dense_quad(self.n, &self.val, x, y) {
                return q;
            }
        }
        simd::band_quads::<1>(self.n, &self.lo, &self.start, [&self.val], x, y)[0]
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

    /// `for_each` of the transpose of a full matrix: f(i, j, A[j, i]) in `for_each`'s order.
    ///
    /// # Panics
    /// If the matrix is not full.
    pub fn for_each_transposed(&self, mut f: impl FnMut(usize, usize, f64)) {
        assert!(self.is_full(), "the transpose of a full matrix");
        let n = self.n;
        for i in 0..n {
            for j in 0..n {
                f(i, j, self.val[j * n + i]);
            }
        }
    }

    /// Full, and equal to its transpose (sign = 1) or to its negative (sign = −1) entry by entry,
    /// bit for bit.
    pub fn is_exactly_symmetric(&self, sign: f64) -> bool {
        let n = self.n;
        self.is_full() && (0..n).all(|i| (0..=i).all(|j| self.val[i * n + j] == sign * self.val[j * n + i]))
    }

    /// y += c · (Aᵀ x + Bᵀ u + Cᵀ v) for full A, B, C: each stored row read as a column,
    /// Σ_j x_j A[j, :]; for n ≤ 20 with the whole of y in registers, no horizontal sums (0.68 k
    /// instructions a call at n = 15, 18 against 1.06 k for `mul_add3`'s row kernel, which sums
    /// every row's lanes; callgrind, Section 5).
    pub fn mul_add3_transposed(c: f64, a: (&ProfileMatrix, &[f64]), b: (&ProfileMatrix, &[f64]), d: (&ProfileMatrix, &[f64]), y: &mut [f64]) {
        let n = a.0.n;
        assert!([a.0, b.0, d.0].iter().all(|m| m.is_full() && m.n == n));
        let t = [(&a.0.val[..], a.1), (&b.0.val[..], b.1), (&d.0.val[..], d.1)];
        if simd::dense_tmul_add3(n, t, c, y) {
            return;
        }
        for (m, x) in t {
            for (j, xj) in x[..n].iter().enumerate() {
                for (yi, v) in y[..n].iter_mut().zip(&m[j * n..(j + 1) * n]) {
                    *yi += c * v * xj;
                }
            }
        }
    }
}

/// The kernels of the step, compiled twice: for the baseline and, chosen at run time, for AVX2 and
/// FMA (the reduced bodies' dense 15 x 15 and 18 x 18 blocks: forming C and K and the residual's
/// matrix-vector products were 34 % of the reduced Section 5 step in scalar code). Public, hidden, for
/// the tests of both compilations (`tests/solver/unit/profile_simd.rs`).
#[doc(hidden)]
pub mod simd {
    #[inline(always)]
    fn madd<const FMA: bool>(a: f64, b: f64, c: f64) -> f64 {
        if FMA { a.mul_add(b, c) } else { a * b + c }
    }

    #[inline(always)]
    pub fn lincomb4_imp<const FMA: bool>(v: &mut [f64], c: [f64; 4], a: [&[f64]; 4], first: bool) {
        let n = v.len();
        let (a0, a1, a2, a3) = (&a[0][..n], &a[1][..n], &a[2][..n], &a[3][..n]);
        // In four-element chunks so that the compiler keeps them in one vector register each.
        let (vc, vr) = v.as_chunks_mut::<4>();
        let ((c0, r0), (c1, r1), (c2, r2), (c3, r3)) = (a0.as_chunks::<4>(), a1.as_chunks::<4>(), a2.as_chunks::<4>(), a3.as_chunks::<4>());
        let m = vc.len().min(c0.len()).min(c1.len()).min(c2.len()).min(c3.len());
        let one = |base: f64, x0: f64, x1: f64, x2: f64, x3: f64| madd::<FMA>(c[3], x3, madd::<FMA>(c[2], x2, madd::<FMA>(c[1], x1, madd::<FMA>(c[0], x0, base))));
        for j in 0..m {
            let (w, x0, x1, x2, x3) = (&mut vc[j], &c0[j], &c1[j], &c2[j], &c3[j]);
            for k in 0..4 {
                let base = if first { 0.0 } else { w[k] };
                w[k] = one(base, x0[k], x1[k], x2[k], x3[k]);
            }
        }
        for k in 0..vr.len().min(r0.len()).min(r1.len()).min(r2.len()).min(r3.len()) {
            let base = if first { 0.0 } else { vr[k] };
            vr[k] = one(base, r0[k], r1[k], r2[k], r3[k]);
        }
    }

    /// y_i += c Σ_t (A_t x_t)_i. Rows are taken four at a time where they store the same columns
    /// (every row of a reduced body, and the first four of each node's six in an FE body), so that each
    /// load of x serves four rows; each row's products of every term go into one set of four lanes,
    /// reduced once (a dot per row and term spent more on its reduction and tail than on the products
    /// of a reduced body's 15- or 18-entry rows).
    #[inline(always)]
    pub fn row_products_imp<const FMA: bool, F: FnMut(usize, f64)>(n: usize, lo: &[usize], start: &[usize], t: [(&[f64], &[f64]); 3], terms: usize, emit: &mut F) {
        let reduce = |a: [f64; 4], tail: f64| (a[0] + a[2]) + (a[1] + a[3]) + tail;
        let mut i = 0;
        while i < n {
            let (s, e) = (start[i], start[i + 1]);
            let len = e - s;
            let a = lo[i];
            if i + 4 <= n && (1..4).all(|r| lo[i + r] == a && start[i + r + 1] - start[i + r] == len) {
                let mut acc = [[0.0; 4]; 4];
                let mut tail = [0.0; 4];
                for (m, x) in t.iter().take(terms) {
                    let (xc, xr) = x[a..a + len].as_chunks::<4>();
                    let rows: [(&[[f64; 4]], &[f64]); 4] = std::array::from_fn(|r| m[start[i + r]..start[i + r] + len].as_chunks::<4>());
                    for j in 0..xc.len() {
                        let xj = &xc[j];
                        for r in 0..4 {
                            let mj = &rows[r].0[j];
                            for k in 0..4 {
                                acc[r][k] = madd::<FMA>(mj[k], xj[k], acc[r][k]);
                            }
                        }
                    }
                    // The last len % 4 columns, column by column for the four rows.
                    let tl = xr.len();
                    let mr: [&[f64]; 4] = std::array::from_fn(|r| &rows[r].1[..tl]);
                    for j in 0..tl {
                        for r in 0..4 {
                            tail[r] = madd::<FMA>(mr[r][j], xr[j], tail[r]);
                        }
                    }
                }
                for r in 0..4 {
                    emit(i + r, reduce(acc[r], tail[r]));
                }
                i += 4;
            } else {
                let mut acc = [0.0; 4];
                let mut tail = 0.0;
                for (m, x) in t.iter().take(terms) {
                    let ((cm, rm), (cx, rx)) = (m[s..e].as_chunks::<4>(), x[a..a + len].as_chunks::<4>());
                    for (p, q) in rm.iter().zip(rx) {
                        tail = madd::<FMA>(*p, *q, tail);
                    }
                    for j in 0..cm.len().min(cx.len()) {
                        let (p, q) = (&cm[j], &cx[j]);
                        for k in 0..4 {
                            acc[k] = madd::<FMA>(p[k], q[k], acc[k]);
                        }
                    }
                }
                emit(i, reduce(acc, tail));
                i += 1;
            }
        }
    }

    /// Whether the CPU has AVX2 and FMA (the `_avx` compilations may then be called).
    #[cfg(target_arch = "x86_64")]
    pub fn avx2_fma() -> bool {
        std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
    }

    /// # Safety
    /// The CPU must have AVX2 and FMA (`avx2_fma`).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    pub unsafe fn lincomb4_avx(v: &mut [f64], c: [f64; 4], a: [&[f64]; 4], first: bool) {
        lincomb4_imp::<true>(v, c, a, first)
    }

    /// # Safety
    /// The CPU must have AVX2 and FMA (`avx2_fma`).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    pub unsafe fn row_products_avx<F: FnMut(usize, f64)>(n: usize, lo: &[usize], start: &[usize], t: [(&[f64], &[f64]); 3], terms: usize, emit: &mut F) {
        row_products_imp::<true, F>(n, lo, start, t, terms, emit)
    }

    /// Calls emit(i, Σ_t (A_t x_t)_i) for every row i, over the first `terms` of t, the A_t stored
    /// on the profile (lo, start).
    #[inline]
    fn row_products<F: FnMut(usize, f64)>(n: usize, lo: &[usize], start: &[usize], t: [(&[f64], &[f64]); 3], terms: usize, emit: &mut F) {
        #[cfg(target_arch = "x86_64")]
        if avx2_fma() {
            // SAFETY: the CPU has the features the function is compiled for.
            return unsafe { row_products_avx(n, lo, start, t, terms, emit) };
        }
        row_products_imp::<false, F>(n, lo, start, t, terms, emit)
    }

    /// y += c Σ_t A_t x_t for three full n × n row-major A_t, in AVX2 + FMA intrinsics: four rows
    /// at a time, each x_t chunk loaded once for the four, the last n mod 4 columns by masked loads
    /// (the row kernel above spent as much on those scalar tails as on the vector part at n = 15).
    /// False, with y untouched, where the CPU lacks the features.
    pub fn dense_mul_add3(n: usize, t: [(&[f64], &[f64]); 3], c: f64, y: &mut [f64]) -> bool {
        #[cfg(target_arch = "x86_64")]
        if avx2_fma() {
            assert!(t.iter().all(|(a, x)| a.len() >= n * n && x.len() >= n) && y.len() >= n);
            // SAFETY: the CPU has the features; the sizes are asserted.
            unsafe {
                match n.div_ceil(4) {
                    1 => dense_rows_xs_avx::<3, 1>(n, t, c, y),
                    2 => dense_rows_xs_avx::<3, 2>(n, t, c, y),
                    3 => dense_rows_xs_avx::<3, 3>(n, t, c, y),
                    4 => dense_rows_xs_avx::<3, 4>(n, t, c, y),
                    5 => dense_rows_xs_avx::<3, 5>(n, t, c, y),
                    _ => dense_rows_avx::<3>(n, t, c, y),
                }
            }
            return true;
        }
        let _ = (n, t, c, y);
        false
    }

    /// y += c Σ_t A_tᵀ x_t for three full n × n row-major A_t, n ≤ 20 (`dense_cols_avx`); false, with
    /// y untouched, otherwise or without the features.
    pub fn dense_tmul_add3(n: usize, t: [(&[f64], &[f64]); 3], c: f64, y: &mut [f64]) -> bool {
        #[cfg(target_arch = "x86_64")]
        if avx2_fma() && (1..=20).contains(&n) {
            assert!(t.iter().all(|(a, x)| a.len() >= n * n && x.len() >= n) && y.len() >= n);
            // SAFETY: the CPU has the features; the sizes are asserted, 1 ≤ n ≤ 20.
            unsafe {
                match n.div_ceil(4) {
                    1 => dense_cols_avx::<3, 1>(n, t, c, y),
                    2 => dense_cols_avx::<3, 2>(n, t, c, y),
                    3 => dense_cols_avx::<3, 3>(n, t, c, y),
                    4 => dense_cols_avx::<3, 4>(n, t, c, y),
                    _ => dense_cols_avx::<3, 5>(n, t, c, y),
                }
            }
            return true;
        }
        let _ = (n, t, c, y);
        false
    }

    /// `dense_tmul_add3` for n ≤ 4 Q: Σ_j x_t[j] A_t[j, :] over the rows of each A_t, each row's Q
    /// chunks multiplied by the broadcast x_t[j] into Q accumulators per matrix, summed and added to
    /// y once (only the last row's last chunk is a masked load, and y's last chunk is masked).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn dense_cols_avx<const T: usize, const Q: usize>(n: usize, t: [(&[f64], &[f64]); T], c: f64, y: &mut [f64]) {
        use std::arch::x86_64::*;
        assert!(n > 4 * (Q - 1) && n <= 4 * Q && t.iter().all(|(a, x)| a.len() >= n * n && x.len() >= n) && y.len() >= n);
        let mask = lanes(n - 4 * (Q - 1));
        // One set of accumulators per matrix: three independent chains instead of one three times as long.
        let mut acc = [[_mm256_setzero_pd(); Q]; T];
        for (acc, (a, x)) in acc.iter_mut().zip(t) {
            // Rows before the last read their last chunk whole: the lanes past n hold the next row's
            // first entries, which only reach y's lanes past n, never stored.
            for (j, xj) in x[..n - 1].iter().enumerate() {
                let xb = _mm256_set1_pd(*xj);
                // SAFETY: row j ≤ n − 2; its last read, j n + 4Q − 1 ≤ (n − 2) n + n + 2 (4Q ≤ n + 3), lies
                // below n n for n ≥ 3, and is entry 3 of 4 for n = 2.
                let row = unsafe { a.as_ptr().add(j * n) };
                for (q, acc) in acc.iter_mut().enumerate() {
                    *acc = _mm256_fmadd_pd(unsafe { _mm256_loadu_pd(row.add(4 * q)) }, xb, *acc);
                }
            }
            let xb = _mm256_set1_pd(x[n - 1]);
            // SAFETY: the last row's chunks below 4 (Q − 1) < n, its last chunk masked to lanes below n.
            let row = unsafe { a.as_ptr().add((n - 1) * n) };
            for (q, acc) in acc.iter_mut().enumerate() {
                let av = unsafe { if q + 1 < Q { _mm256_loadu_pd(row.add(4 * q)) } else { _mm256_maskload_pd(row.add(4 * q), mask) } };
                *acc = _mm256_fmadd_pd(av, xb, *acc);
            }
        }
        let cv = _mm256_set1_pd(c);
        for q in 0..Q {
            let mut sum = acc[0][q];
            for acc in &acc[1..] {
                sum = _mm256_add_pd(sum, acc[q]);
            }
            // SAFETY: entries 4q .. 4q + 4 of y below n, the last chunk masked.
            unsafe {
                let yp = y.as_mut_ptr().add(4 * q);
                if q + 1 < Q {
                    _mm256_storeu_pd(yp, _mm256_fmadd_pd(cv, sum, _mm256_loadu_pd(yp)));
                } else {
                    _mm256_maskstore_pd(yp, mask, _mm256_fmadd_pd(cv, sum, _mm256_maskload_pd(yp, mask)));
                }
            }
        }
    }

    /// xᵀ A y for a full n × n row-major A (`dense_quads`); none without the features.
    pub fn dense_quad(n: usize, a: &[f64], x: &[f64], y: &[f64]) -> Option<f64> {
        dense_quads::<1>(n, [a], x, y).map(|q| q[0])
    }

    /// xᵀ A_t y for T full n × n row-major A_t at once, each chunk of y loaded once for all of them
    /// (the energies and momenta of the outputs take nine of these per reduced body and step, in
    /// three such groups); none without the features.
    pub fn dense_quads<const T: usize>(n: usize, a: [&[f64]; T], x: &[f64], y: &[f64]) -> Option<[f64; T]> {
        #[cfg(target_arch = "x86_64")]
        if avx2_fma() {
            assert!(a.iter().all(|a| a.len() >= n * n) && x.len() >= n && y.len() >= n);
            // SAFETY: the CPU has the features; the sizes are asserted.
            return Some(unsafe { dense_quads_avx::<T>(n, a, x, y) });
        }
        let _ = (n, a, x, y);
        None
    }

    /// The mask of lanes 0 .. k of a chunk of four, for masked loads and stores (a lane is read or
    /// written where its mask's top bit is set).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    fn lanes(k: usize) -> std::arch::x86_64::__m256i {
        use std::arch::x86_64::_mm256_setr_epi64x;
        _mm256_setr_epi64x(if k > 0 { -1 } else { 0 }, if k > 1 { -1 } else { 0 }, if k > 2 { -1 } else { 0 }, if k > 3 { -1 } else { 0 })
    }

    /// `dense_quads` as (Σ_i x_i A_t[i, :]) · y: the rows of each A_t, weighted by x, summed into
    /// registers over a block of 16 columns, then the block's lanes weighted by y and reduced once.
    /// (Row by row, (A_t y)_i weighted by x_i, each row's lanes were reduced on their own: half of
    /// the kernel's instructions at n = 15, 18.)
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn dense_quads_avx<const T: usize>(n: usize, a: [&[f64]; T], x: &[f64], y: &[f64]) -> [f64; T] {
        let mut out = [0.0; T];
        let mut c0 = 0;
        while c0 < n {
            let w = (n - c0).min(16);
            // SAFETY (the blocks): columns c0 .. c0 + w < n of every row, as `quads_block` needs.
            let q = unsafe {
                match (w.div_ceil(4), w % 4 != 0) {
                    (4, false) => quads_block::<T, 4, false>(n, a, x, y, c0),
                    (4, true) => quads_block::<T, 4, true>(n, a, x, y, c0),
                    (3, false) => quads_block::<T, 3, false>(n, a, x, y, c0),
                    (3, true) => quads_block::<T, 3, true>(n, a, x, y, c0),
                    (2, false) => quads_block::<T, 2, false>(n, a, x, y, c0),
                    (2, true) => quads_block::<T, 2, true>(n, a, x, y, c0),
                    (1, false) => quads_block::<T, 1, false>(n, a, x, y, c0),
                    _ => quads_block::<T, 1, true>(n, a, x, y, c0),
                }
            };
            for t in 0..T {
                out[t] += q[t];
            }
            c0 += 16;
        }
        out
    }

    /// Σ_i x_i A_t[i, c0 .. c0 + w] · y[c0 .. c0 + w] for each t, w = 4 R columns, or 4 R − 4 + (n − c0)
    /// mod 4 when `MASKED` (the last register then loads only the lanes below n).
    ///
    /// # Safety
    /// AVX2 and FMA; every A_t holds n × n entries, x and y n, and the block's columns are below n.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    unsafe fn quads_block<const T: usize, const R: usize, const MASKED: bool>(n: usize, a: [&[f64]; T], x: &[f64], y: &[f64], c0: usize) -> [f64; T] {
        use std::arch::x86_64::*;
        let tail = (n - c0) % 4;
        let mask = lanes(tail);
        // SAFETY (all reads): register r covers columns c0 + 4r .. c0 + 4r + 4, below n but for the
        // masked last one, whose loaded lanes are below n.
        let load = |p: *const f64, r: usize| unsafe { if MASKED && r == R - 1 { _mm256_maskload_pd(p.add(4 * r), mask) } else { _mm256_loadu_pd(p.add(4 * r)) } };
        let mut acc = [[_mm256_setzero_pd(); R]; T];
        for i in 0..n {
            let xb = _mm256_set1_pd(x[i]);
            for t in 0..T {
                let row = unsafe { a[t].as_ptr().add(i * n + c0) };
                for r in 0..R {
                    acc[t][r] = _mm256_fmadd_pd(load(row, r), xb, acc[t][r]);
                }
            }
        }
        let yp = unsafe { y.as_ptr().add(c0) };
        let mut out = [0.0; T];
        for t in 0..T {
            let mut s = _mm256_mul_pd(acc[t][0], load(yp, 0));
            for r in 1..R {
                s = _mm256_fmadd_pd(acc[t][r], load(yp, r), s);
            }
            let h = _mm_add_pd(_mm256_castpd256_pd128(s), _mm256_extractf128_pd::<1>(s));
            out[t] = _mm_cvtsd_f64(_mm_add_sd(h, _mm_unpackhi_pd(h, h)));
        }
        out
    }

    /// y += c Σ_t A_t x_t for the full row-major A_t: four rows at a time, each x_t chunk loaded once
    /// for the four, the last n mod 4 columns by masked loads; the four rows' lanes are reduced
    /// together (two horizontal adds and a swap of halves) and y updated by one vector FMA.
    ///
    /// # Safety
    /// The CPU must have AVX2 and FMA; every A_t holds n × n entries, every x_t and y n.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn dense_rows_avx<const T: usize>(n: usize, t: [(&[f64], &[f64]); T], c: f64, y: &mut [f64]) {
        use std::arch::x86_64::*;
        let full = n / 4 * 4;
        let mask = lanes(n - full);
        let cv = _mm256_set1_pd(c);
        let mut i = 0;
        while i < n {
            let r = (n - i).min(4);
            let mut acc = [_mm256_setzero_pd(); 4];
            for (a, x) in t {
                // SAFETY (all pointer reads): rows i + k.min(r − 1) < n of n entries each, chunks
                // below `full`, the masked chunk's lanes below n.
                let rows: [*const f64; 4] = std::array::from_fn(|k| unsafe { a.as_ptr().add((i + k.min(r - 1)) * n) });
                let mut q = 0;
                while q < full {
                    let xv = unsafe { _mm256_loadu_pd(x.as_ptr().add(q)) };
                    for k in 0..4 {
                        acc[k] = _mm256_fmadd_pd(unsafe { _mm256_loadu_pd(rows[k].add(q)) }, xv, acc[k]);
                    }
                    q += 4;
                }
                if full < n {
                    let xv = unsafe { _mm256_maskload_pd(x.as_ptr().add(full), mask) };
                    for k in 0..4 {
                        acc[k] = _mm256_fmadd_pd(unsafe { _mm256_maskload_pd(rows[k].add(full), mask) }, xv, acc[k]);
                    }
                }
            }
            // SAFETY: rows i .. i + r of y, r ≤ 4 (asserted by the caller's sizes).
            unsafe { add_row_sums(acc, cv, &mut y[i..i + r]) };
            i += 4;
        }
    }

    /// y[k] += c · (the sum of acc[k]'s four lanes) for the k < y.len() ≤ 4 rows of a block:
    /// [a0+a1, b0+b1, a2+a3, b2+b3] and the same for rows c, d, then the halves crossed and added,
    /// and y updated by one vector FMA (masked for fewer than four rows).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    unsafe fn add_row_sums(acc: [std::arch::x86_64::__m256d; 4], cv: std::arch::x86_64::__m256d, y: &mut [f64]) {
        use std::arch::x86_64::*;
        let r = y.len();
        assert!(r <= 4);
        let (h01, h23) = (_mm256_hadd_pd(acc[0], acc[1]), _mm256_hadd_pd(acc[2], acc[3]));
        let sums = _mm256_add_pd(_mm256_permute2f128_pd::<0x20>(h01, h23), _mm256_permute2f128_pd::<0x31>(h01, h23));
        // SAFETY: the r ≤ 4 entries of y, all four or the first r by a masked load and store.
        unsafe {
            let yp = y.as_mut_ptr();
            if r == 4 {
                _mm256_storeu_pd(yp, _mm256_fmadd_pd(cv, sums, _mm256_loadu_pd(yp)));
            } else {
                let m = lanes(r);
                _mm256_maskstore_pd(yp, m, _mm256_fmadd_pd(cv, sums, _mm256_maskload_pd(yp, m)));
            }
        }
    }

    /// `dense_rows_avx` for n ≤ 4 Q with each x_t held in Q registers: the four rows of a block
    /// then take 4 Q multiply-adds with no loads of x and no column loop, and their sums go into y
    /// once per matrix (1.4 k instructions a call of the general kernel on average at n = 15, 18;
    /// 0.9 k and 1.1 k this way).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn dense_rows_xs_avx<const T: usize, const Q: usize>(n: usize, t: [(&[f64], &[f64]); T], c: f64, y: &mut [f64]) {
        use std::arch::x86_64::*;
        assert!(n > 4 * (Q - 1) && n <= 4 * Q && t.iter().all(|(a, x)| a.len() >= n * n && x.len() >= n) && y.len() >= n);
        let mask = lanes(n - 4 * (Q - 1));
        let cv = _mm256_set1_pd(c);
        for (a, x) in t {
            // SAFETY (all pointer reads): chunks q < Q − 1 lie below 4 (Q − 1) < n, the last one is
            // masked to its lanes below n; rows i + k.min(r − 1) < n.
            let xs: [__m256d; Q] = std::array::from_fn(|q| unsafe { if q + 1 < Q { _mm256_loadu_pd(x.as_ptr().add(4 * q)) } else { _mm256_maskload_pd(x.as_ptr().add(4 * q), mask) } });
            let mut i = 0;
            while i < n {
                let r = (n - i).min(4);
                let rows: [*const f64; 4] = std::array::from_fn(|k| unsafe { a.as_ptr().add((i + k.min(r - 1)) * n) });
                let mut acc = [_mm256_setzero_pd(); 4];
                for q in 0..Q {
                    for k in 0..4 {
                        let av = unsafe { if q + 1 < Q { _mm256_loadu_pd(rows[k].add(4 * q)) } else { _mm256_maskload_pd(rows[k].add(4 * q), mask) } };
                        acc[k] = _mm256_fmadd_pd(av, xs[q], acc[k]);
                    }
                }
                // SAFETY: as above.
                unsafe { add_row_sums(acc, cv, &mut y[i..i + r]) };
                i += 4;
            }
        }
    }

    /// y_i += c Σ_t (A_t x_t)_i.
    pub fn mul_add3(n: usize, lo: &[usize], start: &[usize], t: [(&[f64], &[f64]); 3], terms: usize, c: f64, y: &mut [f64]) {
        row_products(n, lo, start, t, terms, &mut |i, v| y[i] += c * v);
    }

    /// xᵀ A_t y for T matrices stored on one profile (lo, start), row by row, each chunk of y loaded
    /// once for the T rows. (Through the product kernel, one form at a time, the full model's outputs
    /// took 207 M instructions over the Section 5 scene; so 114 M.)
    pub fn band_quads<const T: usize>(n: usize, lo: &[usize], start: &[usize], a: [&[f64]; T], x: &[f64], y: &[f64]) -> [f64; T] {
        #[cfg(target_arch = "x86_64")]
        if avx2_fma() {
            // SAFETY: the CPU has the features the function is compiled for.
            return unsafe { band_quads_avx::<T>(n, lo, start, a, x, y) };
        }
        band_quads_imp::<false, T>(n, lo, start, a, x, y)
    }

    /// `band_quads_imp` in AVX2 + FMA intrinsics (the compiler left that one's lanes scalar): each
    /// row's chunks of four, the last len mod 4 entries by masked loads, one horizontal sum per row.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn band_quads_avx<const T: usize>(n: usize, lo: &[usize], start: &[usize], a: [&[f64]; T], x: &[f64], y: &[f64]) -> [f64; T] {
        use std::arch::x86_64::*;
        assert!(start.len() > n && lo.len() >= n && x.len() >= n && a.iter().all(|m| m.len() >= start[n]));
        let mut out = [0.0; T];
        for i in 0..n {
            let (s, len, c) = (start[i], start[i + 1] - start[i], lo[i]);
            assert!(c + len <= y.len());
            let (full, mask) = (len / 4 * 4, lanes(len % 4));
            let yp = unsafe { y.as_ptr().add(c) };
            let mut acc = [_mm256_setzero_pd(); T];
            let mut q = 0;
            // SAFETY (all reads): entries s .. s + len of each A_t (asserted ≤ start[n]) and c .. c + len
            // of y (asserted), chunks below `full`, the masked chunk's lanes below len.
            while q < full {
                let yv = unsafe { _mm256_loadu_pd(yp.add(q)) };
                for t in 0..T {
                    acc[t] = _mm256_fmadd_pd(unsafe { _mm256_loadu_pd(a[t].as_ptr().add(s + q)) }, yv, acc[t]);
                }
                q += 4;
            }
            if full < len {
                let yv = unsafe { _mm256_maskload_pd(yp.add(full), mask) };
                for t in 0..T {
                    acc[t] = _mm256_fmadd_pd(unsafe { _mm256_maskload_pd(a[t].as_ptr().add(s + full), mask) }, yv, acc[t]);
                }
            }
            for t in 0..T {
                let h = _mm_add_pd(_mm256_castpd256_pd128(acc[t]), _mm256_extractf128_pd::<1>(acc[t]));
                out[t] += x[i] * _mm_cvtsd_f64(_mm_add_sd(h, _mm_unpackhi_pd(h, h)));
            }
        }
        out
    }

    #[inline(always)]
    pub fn band_quads_imp<const FMA: bool, const T: usize>(n: usize, lo: &[usize], start: &[usize], a: [&[f64]; T], x: &[f64], y: &[f64]) -> [f64; T] {
        let mut out = [0.0; T];
        for i in 0..n {
            let (s, e, c) = (start[i], start[i + 1], lo[i]);
            let yr = &y[c..c + e - s];
            for t in 0..T {
                let row = a[t][s..e].iter().zip(yr).fold(0.0, |acc, (p, q)| madd::<FMA>(*p, *q, acc));
                out[t] = madd::<FMA>(x[i], row, out[t]);
            }
        }
        out
    }

    /// v = Σ c_k a_k over T terms, element by element, each sum in the order k = 0 .. T.
    pub fn lincomb<const T: usize>(v: &mut [f64], c: [f64; T], a: [&[f64]; T]) {
        #[cfg(target_arch = "x86_64")]
        if avx2_fma() {
            // SAFETY: the CPU has the features the function is compiled for.
            return unsafe { lincomb_avx::<T>(v, c, a) };
        }
        lincomb_imp::<false, T>(v, c, a)
    }

    /// `lincomb_imp` in intrinsics, the T coefficients held in registers (compiled from
    /// `lincomb_imp`, the 11-term sum of K came out at twice the instructions of passes of four).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn lincomb_avx<const T: usize>(v: &mut [f64], c: [f64; T], a: [&[f64]; T]) {
        use std::arch::x86_64::*;
        let n = v.len();
        assert!(a.iter().all(|x| x.len() >= n));
        let cv: [__m256d; T] = c.map(|x| _mm256_set1_pd(x));
        let full = n / 4 * 4;
        let mut i = 0;
        while i < full {
            let mut acc = _mm256_setzero_pd();
            for t in 0..T {
                // SAFETY: i + 4 ≤ full ≤ n ≤ a_t.len() (asserted).
                acc = _mm256_fmadd_pd(cv[t], unsafe { _mm256_loadu_pd(a[t].as_ptr().add(i)) }, acc);
            }
            // SAFETY: i + 4 ≤ n = v.len().
            unsafe { _mm256_storeu_pd(v.as_mut_ptr().add(i), acc) };
            i += 4;
        }
        for k in full..n {
            let mut acc = 0.0;
            for t in 0..T {
                acc = c[t].mul_add(a[t][k], acc);
            }
            v[k] = acc;
        }
    }

    #[inline(always)]
    fn lincomb_imp<const FMA: bool, const T: usize>(v: &mut [f64], c: [f64; T], a: [&[f64]; T]) {
        let n = v.len();
        let a = a.map(|x| &x[..n]);
        let (vc, vr) = v.as_chunks_mut::<4>();
        let chunks: [&[[f64; 4]]; T] = a.map(|x| x.as_chunks::<4>().0);
        for (j, w) in vc.iter_mut().enumerate() {
            let mut acc = [0.0; 4];
            for t in 0..T {
                let x = &chunks[t][j];
                for k in 0..4 {
                    acc[k] = madd::<FMA>(c[t], x[k], acc[k]);
                }
            }
            *w = acc;
        }
        let base = n / 4 * 4;
        for (k, w) in vr.iter_mut().enumerate() {
            let mut acc = 0.0;
            for t in 0..T {
                acc = madd::<FMA>(c[t], a[t][base + k], acc);
            }
            *w = acc;
        }
    }

    /// v = Σ c_k a_k (+ v unless `first`), element by element.
    pub fn lincomb4(v: &mut [f64], c: [f64; 4], a: [&[f64]; 4], first: bool) {
        #[cfg(target_arch = "x86_64")]
        if avx2_fma() {
            // SAFETY: the CPU has the features the function is compiled for.
            return unsafe { lincomb4_avx(v, c, a, first) };
        }
        lincomb4_imp::<false>(v, c, a, first)
    }
}
