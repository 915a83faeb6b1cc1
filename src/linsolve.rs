//! The saddle-point solve K̂ Δz = r of each Newton iteration (Eq. 39), by faer's sparse LU with a
//! symbolic factorization computed once for the model's fixed sparsity pattern.

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::sparse::linalg::lu::{LuSymbolicParams, NumericLu, SymbolicLu, factorize_symbolic_lu};
use faer::sparse::{SparseColMat, Triplet};
use faer::linalg::lu::partial_pivoting::factor as dense_factor;
use faer::{Conj, Mat, Par};

/// Dense storage for small or dense systems (a reduced model's K̂ is full): assembled straight into
/// column-major storage and factorized there by faer's partial-pivoting LU, with preallocated
/// permutations and scratch.
struct DenseLu {
    /// Column stride: rows rounded up to a multiple of 8, the padding kept zero, so that the SIMD
    /// kernels never read uninitialized padding (subnormals there slow the factorization several times).
    ld: usize,
    /// K̂ while it is assembled, its LU factors after `factorize`.
    lu: Vec<f64>,
    /// Index into `lu` of each entry in assembly order.
    slots: Vec<usize>,
    perm: Vec<usize>,
    perm_inv: Vec<usize>,
    /// K̂⁻¹ from the factors (same stride), and the product with it (ld entries).
    inv: Vec<f64>,
    tmp: Vec<f64>,
}

/// K̂ with a fixed pattern. Entries are added in a fixed order (the assembly's), each to a
/// precomputed slot of the CSC value array, so that refilling and refactoring never allocate.
pub struct SparseKkt {
    n: usize,
    mat: SparseColMat<usize, f64>,
    slots: Vec<usize>,
    cursor: usize,
    symbolic: SymbolicLu<usize>,
    numeric: NumericLu<usize, f64>,
    mem: MemBuffer,
    rhs: Mat<f64>,
    dense: Option<DenseLu>,
}

impl SparseKkt {
    /// Whether the system is small enough to be factorized densely (n ≤ 64).
    pub fn is_dense(&self) -> bool {
        self.dense.is_some()
    }
}

impl std::fmt::Debug for SparseKkt {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "SparseKkt {{ n: {}, nnz: {} }}", self.n, self.mat.compute_nnz())
    }
}

impl Clone for SparseKkt {
    fn clone(&self) -> Self {
        // The factorization is work storage: a clone refactors before its first solve.
        SparseKkt::new(self.n, &self.pattern()).expect("pattern was valid")
    }
}

impl SparseKkt {
    /// Builds the pattern from the entries (i, j) in the order the assembly will add them.
    pub fn new(n: usize, order: &[(usize, usize)]) -> Result<Self, String> {
        let trip: Vec<_> = order.iter().map(|&(i, j)| Triplet::new(i, j, 1.0)).collect();
        let mat = SparseColMat::<usize, f64>::try_new_from_triplets(n, n, &trip).map_err(|e| format!("pattern: {e:?}"))?;
        let slots = {
            let s = mat.symbolic();
            order
                .iter()
                .map(|&(i, j)| s.col_range(j).start + s.row_idx_of_col_raw(j).binary_search(&i).expect("entry in pattern"))
                .collect()
        };
        // Simplicial numeric LU. With K̂'s factorization kept across steps (3 factorizations in the
        // Section 5 scene's 1500 steps) the solves are what costs, and the simplicial ones are cheaper
        // for the banded FE blocks (callgrind, full model, 30 s: 851 M instructions supernodal, 741 M
        // simplicial); and faer's supernodal numeric LU allocates inside (31 allocations per
        // factorization), the simplicial one not at all (tests/no_alloc.rs). (When every step
        // refactorized, supernodal was 22 % cheaper.)
        let params = LuSymbolicParams { supernodal_flop_ratio_threshold: faer::sparse::linalg::SupernodalThreshold::FORCE_SIMPLICIAL, ..Default::default() };
        let symbolic = factorize_symbolic_lu(mat.symbolic(), params).map_err(|e| format!("symbolic LU: {e:?}"))?;
        // Dense LU for small or dense systems: a reduced model's K̂ is dense blocks plus the border, and
        // faer's sparse LU pays for a pattern it cannot exploit there. Measured on the Section 5 scene
        // (30 s, wall time): fixed-fixed 23+39 modes (n = 91, 49 % filled) 0.58 s sparse, 0.18 s dense;
        // every mode kept (n = 143, 49 %) 1.6 s sparse, 0.46 s dense; the full FE model (n = 143, 12 %)
        // 0.21 s sparse, 0.37 s dense. Small systems (n <= 64) are faster dense at any fill.
        let use_dense = n <= 64 || 4 * mat.compute_nnz() >= n * n;
        let req = StackReq::any_of(&[
            symbolic.factorize_numeric_lu_scratch::<f64>(Par::Seq, Default::default()),
            symbolic.solve_in_place_scratch::<f64>(1, Par::Seq),
            dense_factor::lu_in_place_scratch::<usize, f64>(n, n, Par::Seq, Default::default()),
        ]);
        let dense = use_dense.then(|| {
            let ld = n.next_multiple_of(8);
            DenseLu { ld, lu: vec![0.0; ld * n], slots: order.iter().map(|&(i, j)| j * ld + i).collect(), perm: vec![0; n], perm_inv: vec![0; n], inv: vec![0.0; ld * n], tmp: vec![0.0; ld] }
        });
        Ok(SparseKkt { n, mat, slots, cursor: 0, symbolic, numeric: NumericLu::new(), mem: MemBuffer::new(req), rhs: Mat::zeros(n, 1), dense })
    }

    fn pattern(&self) -> Vec<(usize, usize)> {
        let s = self.mat.symbolic();
        let mut inv = vec![(0, 0); self.mat.compute_nnz()];
        for j in 0..self.n {
            for (k, &i) in s.row_idx_of_col_raw(j).iter().enumerate() {
                inv[s.col_range(j).start + k] = (i, j);
            }
        }
        self.slots.iter().map(|&s| inv[s]).collect()
    }

    /// Starts a refill: every value is zeroed and the next `add` goes to the first slot.
    pub fn begin(&mut self) {
        match self.dense.as_mut() {
            Some(d) => d.lu.fill(0.0),
            None => self.mat.val_mut().fill(0.0),
        }
        self.cursor = 0;
    }

    /// Leaves the next `n` entries as they are (zero after `begin`).
    #[inline]
    pub fn skip(&mut self, n: usize) {
        self.cursor += n;
    }

    /// Adds the next entry in assembly order.
    #[inline]
    pub fn add(&mut self, v: f64) {
        match self.dense.as_mut() {
            Some(d) => d.lu[d.slots[self.cursor]] += v,
            None => self.mat.val_mut()[self.slots[self.cursor]] += v,
        }
        self.cursor += 1;
    }

    /// The assembled values as a dense matrix (between a refill and `factorize`, which overwrites the
    /// dense storage with the factors): for reports such as K̂'s condition number, not for the step.
    pub fn assembled(&self) -> Mat<f64> {
        match self.dense.as_ref() {
            Some(d) => Mat::from_fn(self.n, self.n, |i, j| d.lu[j * d.ld + i]),
            None => self.mat.to_dense(),
        }
    }

    /// True when the refill added exactly the pattern's entries.
    pub fn complete(&self) -> bool {
        self.cursor == self.slots.len()
    }

    /// Numeric LU of the current values; then `solve` reuses it until the next factorization.
    pub fn factorize(&mut self) -> Result<(), String> {
        if let Some(d) = self.dense.as_mut() {
            let n = self.n;
            let lu = faer::MatMut::from_column_major_slice_with_stride_mut(&mut d.lu, n, n, d.ld);
            dense_factor::lu_in_place(lu, &mut d.perm, &mut d.perm_inv, Par::Seq, MemStack::new(&mut self.mem), Default::default());
            // The solves then are one matrix-vector product each: with the factorization kept across
            // steps (`dynamics::REFACTOR_CONTRACTION`) there are about 40 solves per factorization,
            // and faer's triangular solves cost 16 k instructions at n = 44 against 2 k for the
            // product (callgrind, Section 5 scene).
            // K̂⁻¹ = U⁻¹ L⁻¹ P as two triangular solves of the permuted identity, which faer blocks
            // over all columns at once: 111 k instructions at n = 44 against 230 k for
            // `lu::partial_pivoting::inverse`'s triangular inverses and their product (callgrind).
            let lu = faer::MatRef::from_column_major_slice_with_stride(&d.lu, n, n, d.ld);
            d.inv.fill(0.0);
            for (i, &p) in d.perm.iter().enumerate() {
                d.inv[p * d.ld + i] = 1.0;
            }
            let mut inv = faer::MatMut::from_column_major_slice_with_stride_mut(&mut d.inv, n, n, d.ld);
            faer::linalg::triangular_solve::solve_unit_lower_triangular_in_place(lu, inv.as_mut(), Par::Seq);
            faer::linalg::triangular_solve::solve_upper_triangular_in_place(lu, inv.as_mut(), Par::Seq);
            if d.inv.iter().any(|v| !v.is_finite()) {
                return Err("LU factorization failed: K̂ is singular".into());
            }
            return Ok(());
        }
        self.symbolic
            .factorize_numeric_lu(&mut self.numeric, self.mat.as_ref(), Par::Seq, MemStack::new(&mut self.mem), Default::default())
            .map(|_| ())
            .map_err(|e| format!("LU factorization failed: {e:?}"))
    }

    /// `solve` for a right-hand side whose first `head` entries are zero (a constraint-only
    /// correction): with the inverse, the product with its last columns alone.
    pub fn solve_tail(&mut self, x: &mut [f64], head: usize) {
        debug_assert!(x[..head].iter().all(|v| *v == 0.0));
        if let Some(d) = self.dense.as_mut() {
            let n = self.n;
            crate::dense::gemv(&d.inv[head * d.ld..], d.ld, &x[head..], &mut d.tmp);
            x.copy_from_slice(&d.tmp[..n]);
            return;
        }
        self.solve(x);
    }

    /// Solves with the last factorization, in place.
    pub fn solve(&mut self, x: &mut [f64]) {
        if let Some(d) = self.dense.as_mut() {
            let n = self.n;
            // The product with K̂⁻¹ (`dense::gemv`; the padding rows of the inverse are zero).
            crate::dense::gemv(&d.inv, d.ld, x, &mut d.tmp);
            x.copy_from_slice(&d.tmp[..n]);
            return;
        }
        for (i, v) in x.iter().enumerate() {
            self.rhs[(i, 0)] = *v;
        }
        let lu = faer::sparse::linalg::lu::LuRef::new_unchecked(&self.symbolic, &self.numeric);
        lu.solve_in_place_with_conj(Conj::No, self.rhs.as_mut(), Par::Seq, MemStack::new(&mut self.mem));
        for (i, v) in x.iter_mut().enumerate() {
            *v = self.rhs[(i, 0)];
        }
    }
}
