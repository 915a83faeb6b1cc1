//! Products of a small dense matrix with two or three columns, y = A X, for the frame updates of
//! reduced bodies through their FE nodes (A the basis, 66 × 15 on the paper's mesh, and the rows of
//! its projector P, at most 18 × 66, that are not selections, `cms::nodal`). A short matrix such as P
//! is one register block, its whole padded column in registers: all of P (15 × 66) against two
//! columns took 1.4 k instructions so, against 1.9 k for four rows at a time of P stored by rows,
//! which reduced each row's four lanes at the end (callgrind, Section 5).
//!
//! faer's `matmul` spends about 3 k instructions on a 66 × 15 by 15 × 3 product: a third of that
//! in dispatch and packing decisions made again at every call (callgrind, Section 5 scene). Here the
//! matrix is stored once column-major with every column padded to a multiple of four rows, so that
//! the kernel is a fixed register block of rows (up to twelve vectors of four) times the columns of X,
//! compiled for AVX2 + FMA and picked at run time as in `profile`.

use faer::MatRef;

/// Column-major matrix whose columns are padded with zero rows to `ld`, a multiple of four.
#[derive(Debug, Clone, PartialEq)]
pub struct PaddedMat {
    rows: usize,
    cols: usize,
    ld: usize,
    val: Vec<f64>,
}

impl PaddedMat {
    /// The stored values, column by column (`ld` entries each).
    pub fn values(&self) -> &[f64] {
        &self.val
    }

    pub fn from_faer(a: MatRef<'_, f64>) -> Self {
        let (rows, cols) = (a.nrows(), a.ncols());
        let ld = rows.div_ceil(4) * 4;
        let mut val = vec![0.0; ld * cols];
        for j in 0..cols {
            for i in 0..rows {
                val[j * ld + i] = a[(i, j)];
            }
        }
        PaddedMat { rows, cols, ld, val }
    }

    pub fn rows(&self) -> usize {
        self.rows
    }

    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Rows of each column of a product's output, `rows` rounded up to a multiple of four.
    pub fn ld(&self) -> usize {
        self.ld
    }

    /// out_j += Σ_i c_i A[i, j] (the transpose applied to c) for an A of at most eight rows, each
    /// column's eight padded entries against c in two registers (the inertial load of a body from its
    /// seven stacked moment rows, `Substructure::add_inertial_load`).
    ///
    /// # Panics
    /// If A has more than eight rows, c fewer than `rows` entries or out fewer than `cols`.
    pub fn add_transpose_mul8(&self, c: &[f64], out: &mut [f64]) {
        assert!(self.rows <= 8 && c.len() >= self.rows && out.len() >= self.cols);
        let mut cp = [0.0; 8];
        cp[..self.rows].copy_from_slice(&c[..self.rows]);
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
            // SAFETY: the CPU has the features; rows ≤ 8 (asserted), so ld is 4 or 8.
            return unsafe { transpose_mul8_avx(&self.val, self.ld, self.cols, &cp, out) };
        }
        // The padding rows are zero, so a column's ld ≤ 8 entries meet cp's zeros past `rows`.
        let ld = self.ld;
        for (j, o) in out[..self.cols].iter_mut().enumerate() {
            *o += self.val[j * ld..(j + 1) * ld].iter().zip(&cp).map(|(v, c)| v * c).sum::<f64>();
        }
    }

    /// out[c ld + i] = (A x_c)_i for i < ld (the padding rows come out zero).
    ///
    /// # Panics
    /// If an x_c has fewer than `cols` entries or out fewer than C ld.
    pub fn mul_cols<const C: usize>(&self, x: [&[f64]; C], out: &mut [f64]) {
        assert!(C > 0 && x.iter().all(|c| c.len() >= self.cols) && out.len() >= C * self.ld);
        let x = x.map(|c| &c[..self.cols]);
        #[cfg(target_arch = "x86_64")]
        if C <= 3 && std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
            // SAFETY: the CPU has the features the function is compiled for; C ≤ 3.
            return unsafe { mul_cols_avx::<C>(&self.val, self.ld, x, out) };
        }
        mul_cols_imp::<false, C>(&self.val, self.ld, x, out)
    }
}

/// `PaddedMat::add_transpose_mul8` for ld = 4 or 8: four columns at a time, each against c in one or
/// two registers, their four sums reduced together and added to out in one vector.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn transpose_mul8_avx(val: &[f64], ld: usize, cols: usize, c: &[f64; 8], out: &mut [f64]) {
    use std::arch::x86_64::*;
    assert!((ld == 4 || ld == 8) && val.len() >= ld * cols && out.len() >= cols);
    let (c0, c1) = (unsafe { _mm256_loadu_pd(c.as_ptr()) }, unsafe { _mm256_loadu_pd(c.as_ptr().add(4)) });
    let col = |j: usize| -> __m256d {
        // SAFETY: j < cols, and column j holds ld entries from j ld (asserted sizes).
        unsafe {
            let p = val.as_ptr().add(j * ld);
            let lo = _mm256_mul_pd(c0, _mm256_loadu_pd(p));
            if ld == 8 { _mm256_fmadd_pd(c1, _mm256_loadu_pd(p.add(4)), lo) } else { lo }
        }
    };
    let mut j = 0;
    while j + 4 <= cols {
        let (a, b, cc, d) = (col(j), col(j + 1), col(j + 2), col(j + 3));
        // [a0+a1, b0+b1, a2+a3, b2+b3] and the same for c, d; the halves crossed and added.
        let (hab, hcd) = (_mm256_hadd_pd(a, b), _mm256_hadd_pd(cc, d));
        let sums = _mm256_add_pd(_mm256_permute2f128_pd::<0x20>(hab, hcd), _mm256_permute2f128_pd::<0x31>(hab, hcd));
        // SAFETY: j + 4 ≤ cols ≤ out.len().
        unsafe {
            let o = out.as_mut_ptr().add(j);
            _mm256_storeu_pd(o, _mm256_add_pd(_mm256_loadu_pd(o), sums));
        }
        j += 4;
    }
    while j < cols {
        let v = col(j);
        let h = _mm_add_pd(_mm256_castpd256_pd128(v), _mm256_extractf128_pd::<1>(v));
        out[j] += _mm_cvtsd_f64(_mm_add_sd(h, _mm_unpackhi_pd(h, h)));
        j += 1;
    }
}

/// `mul_cols_imp` in AVX2 + FMA intrinsics, the same order of operations: blocks of as many rows as
/// twelve accumulators hold (48 rows for one column of X, 24 for two; 12 for three), the rest in one
/// block. A block reads each entry of A once, as an operand of its FMAs, and broadcasts each x_j
/// once: a matrix of up to 24 padded rows against two columns (P's rows) is one block.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn mul_cols_avx<const C: usize>(val: &[f64], ld: usize, x: [&[f64]; C], out: &mut [f64]) {
    let cols = x[0].len();
    assert!((1..=3).contains(&C) && ld % 4 == 0 && x.iter().all(|c| c.len() == cols) && val.len() >= cols * ld && out.len() >= C * ld);
    // Twelve accumulators, but nine for three columns: twelve, with their three broadcasts and the
    // entries of A, spilled to the stack (16 registers).
    let qmax = if C == 3 { 3 } else { 12 / C };
    let mut r0 = 0;
    while r0 < ld {
        let q = ((ld - r0) / 4).min(qmax);
        // SAFETY: r0 + 4q ≤ ld, and the sizes are asserted.
        unsafe {
            match q {
                1 => block_avx::<C, 1>(val, ld, r0, x, out),
                2 => block_avx::<C, 2>(val, ld, r0, x, out),
                3 => block_avx::<C, 3>(val, ld, r0, x, out),
                4 => block_avx::<C, 4>(val, ld, r0, x, out),
                5 => block_avx::<C, 5>(val, ld, r0, x, out),
                6 => block_avx::<C, 6>(val, ld, r0, x, out),
                _ => block_avx::<C, 12>(val, ld, r0, x, out),
            }
        }
        r0 += 4 * q;
    }
}

/// Rows r0 .. r0 + 4Q of every output column of `mul_cols_avx`, C Q accumulators held over the
/// whole sum (for C = 1 only Q = 12 is reached past 6).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn block_avx<const C: usize, const Q: usize>(val: &[f64], ld: usize, r0: usize, x: [&[f64]; C], out: &mut [f64]) {
    use std::arch::x86_64::*;
    let mut acc = [[_mm256_setzero_pd(); Q]; C];
    for j in 0..x[0].len() {
        // SAFETY (all pointer reads): j < cols, r0 + 4Q ≤ ld (the caller's bounds).
        let col = unsafe { val.as_ptr().add(j * ld + r0) };
        for c in 0..C {
            let xc = _mm256_set1_pd(unsafe { *x[c].get_unchecked(j) });
            for k in 0..Q {
                acc[c][k] = _mm256_fmadd_pd(unsafe { _mm256_loadu_pd(col.add(4 * k)) }, xc, acc[c][k]);
            }
        }
    }
    for c in 0..C {
        for k in 0..Q {
            // SAFETY: c ld + r0 + 4k + 4 ≤ C ld ≤ out.len().
            unsafe { _mm256_storeu_pd(out.as_mut_ptr().add(c * ld + r0 + 4 * k), acc[c][k]) };
        }
    }
}

/// `PaddedMat::mul_cols`' kernel, public for the tests of both compilations.
#[doc(hidden)]
#[inline(always)]
pub fn mul_cols_imp<const FMA: bool, const C: usize>(val: &[f64], ld: usize, x: [&[f64]; C], out: &mut [f64]) {
    let mut r0 = 0;
    while r0 + 12 <= ld {
        block::<FMA, C, 3>(val, ld, r0, x, out);
        r0 += 12;
    }
    while r0 < ld {
        block::<FMA, C, 1>(val, ld, r0, x, out);
        r0 += 4;
    }
}

/// Rows r0 .. r0 + 4Q of every output column: 4Q × C accumulators held over the whole sum.
#[inline(always)]
fn block<const FMA: bool, const C: usize, const Q: usize>(val: &[f64], ld: usize, r0: usize, x: [&[f64]; C], out: &mut [f64]) {
    let madd = |a: f64, b: f64, c: f64| if FMA { a.mul_add(b, c) } else { a * b + c };
    let mut acc = [[[0.0; 4]; Q]; C];
    let cols = x[0].len();
    assert!(x.iter().all(|c| c.len() == cols) && r0 + 4 * Q <= ld && val.len() >= cols * ld);
    for j in 0..cols {
        // SAFETY: j < cols = every x_c's length, and (j + 1) ld ≤ val.len() with r0 + 4Q ≤ ld (asserted).
        let (rows, _) = unsafe { val.get_unchecked(j * ld + r0..j * ld + r0 + 4 * Q) }.as_chunks::<4>();
        for c in 0..C {
            let xc = unsafe { *x[c].get_unchecked(j) };
            for q in 0..Q {
                for l in 0..4 {
                    acc[c][q][l] = madd(rows[q][l], xc, acc[c][q][l]);
                }
            }
        }
    }
    for c in 0..C {
        for q in 0..Q {
            out[c * ld + r0 + 4 * q..c * ld + r0 + 4 * q + 4].copy_from_slice(&acc[c][q]);
        }
    }
}

/// out = A x for a column-major A with column stride `ld` (a multiple of four, the padding rows
/// zero or finite) and x.len() columns; out holds ld entries. One column: blocks of 48 rows in twelve
/// registers, the rest in one block (the dense K̂⁻¹ of a reduced model's solves, 44 × 44 in a stride
/// of 48, is one block: a solve 0.95 k instructions against 1.5 k in blocks of 32 and 4 rows, which
/// broadcast every x_j once per block; faer's matrix-vector product took 2.7 k).
///
/// # Panics
/// If `val` holds fewer than x.len() columns or `out` fewer than ld entries.
pub fn gemv(val: &[f64], ld: usize, x: &[f64], out: &mut [f64]) {
    assert!(ld % 4 == 0 && val.len() >= x.len() * ld && out.len() >= ld);
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        let mut r0 = 0;
        while r0 + 48 <= ld {
            // SAFETY: the CPU has the features; r0 + 48 ≤ ld and the sizes are asserted.
            unsafe { gemv_block_avx::<12>(val, ld, r0, x, out) };
            r0 += 48;
        }
        // The rest in one block where it fits (each block broadcasts every x_j once).
        // SAFETY: as above, each block ends at or before ld.
        unsafe {
            match ld - r0 {
                44 => gemv_block_avx::<11>(val, ld, r0, x, out),
                40 => gemv_block_avx::<10>(val, ld, r0, x, out),
                36 => gemv_block_avx::<9>(val, ld, r0, x, out),
                32 => gemv_block_avx::<8>(val, ld, r0, x, out),
                28 => gemv_block_avx::<7>(val, ld, r0, x, out),
                24 => gemv_block_avx::<6>(val, ld, r0, x, out),
                20 => gemv_block_avx::<5>(val, ld, r0, x, out),
                16 => gemv_block_avx::<4>(val, ld, r0, x, out),
                12 => gemv_block_avx::<3>(val, ld, r0, x, out),
                8 => gemv_block_avx::<2>(val, ld, r0, x, out),
                4 => gemv_block_avx::<1>(val, ld, r0, x, out),
                _ => {}
            }
        }
        return;
    }
    mul_cols_imp::<false, 1>(val, ld, [x], out)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn gemv_block_avx<const Q: usize>(val: &[f64], ld: usize, r0: usize, x: &[f64], out: &mut [f64]) {
    use std::arch::x86_64::*;
    let mut acc = [_mm256_setzero_pd(); Q];
    for (j, xj) in x.iter().enumerate() {
        // SAFETY: column j < x.len() of ld entries, rows r0 + 4Q ≤ ld (the callers' bounds).
        let col = unsafe { val.as_ptr().add(j * ld + r0) };
        let xv = _mm256_set1_pd(*xj);
        for k in 0..Q {
            acc[k] = _mm256_fmadd_pd(unsafe { _mm256_loadu_pd(col.add(4 * k)) }, xv, acc[k]);
        }
    }
    for k in 0..Q {
        // SAFETY: r0 + 4Q ≤ ld ≤ out.len().
        unsafe { _mm256_storeu_pd(out.as_mut_ptr().add(r0 + 4 * k), acc[k]) };
    }
}
