//! The saddle-point solve K̂ Δz = r of each Newton iteration (Eq. 39), by faer's sparse LU with a
//! symbolic factorization computed once for the model's fixed sparsity pattern.

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::sparse::linalg::lu::{LuSymbolicParams, NumericLu, SymbolicLu, factorize_symbolic_lu};
use faer::sparse::{SparseColMat, Triplet};
use faer::linalg::lu::partial_pivoting::{factor as dense_factor, solve as dense_solve};
use faer::{Conj, Mat, Par};

/// Dense storage for small or dense systems (a reduced model's K̂ is full): faer's partial-pivoting
/// LU in place, with preallocated permutations and scratch.
struct DenseLu {
    /// Rows rounded up to a multiple of 8 and zeroed, so that the SIMD kernels never read
    /// uninitialized padding (which, when it holds subnormals, slows the factorization several times).
    lu: Mat<f64>,
    values: Vec<f64>,
    perm: Vec<usize>,
    perm_inv: Vec<usize>,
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
        let symbolic = factorize_symbolic_lu(mat.symbolic(), LuSymbolicParams::default()).map_err(|e| format!("symbolic LU: {e:?}"))?;
        // Dense LU for small systems (the reduced models): about 3x faster than the sparse path there.
        let use_dense = n <= 64;
        let req = StackReq::any_of(&[
            symbolic.factorize_numeric_lu_scratch::<f64>(Par::Seq, Default::default()),
            symbolic.solve_in_place_scratch::<f64>(1, Par::Seq),
            dense_factor::lu_in_place_scratch::<usize, f64>(n, n, Par::Seq, Default::default()),
            dense_solve::solve_in_place_scratch::<usize, f64>(n, 1, Par::Seq),
        ]);
        let dense = use_dense.then(|| DenseLu { lu: Mat::zeros(n.next_multiple_of(8), n), values: vec![0.0; n * n], perm: vec![0; n], perm_inv: vec![0; n] });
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
        self.mat.val_mut().fill(0.0);
        self.cursor = 0;
    }

    /// Adds the next entry in assembly order.
    #[inline]
    pub fn add(&mut self, v: f64) {
        let s = self.slots[self.cursor];
        self.mat.val_mut()[s] += v;
        self.cursor += 1;
    }

    /// True when the refill added exactly the pattern's entries.
    pub fn complete(&self) -> bool {
        self.cursor == self.slots.len()
    }

    /// Numeric LU of the current values; then `solve` reuses it until the next factorization.
    pub fn factorize(&mut self) -> Result<(), String> {
        if let Some(d) = self.dense.as_mut() {
            let n = self.n;
            d.values.iter_mut().for_each(|v| *v = 0.0);
            let s = self.mat.symbolic();
            let vals = self.mat.val();
            for j in 0..n {
                for (k, &i) in s.row_idx_of_col_raw(j).iter().enumerate() {
                    d.values[j * n + i] = vals[s.col_range(j).start + k];
                }
            }
            let mut lu = d.lu.as_mut().submatrix_mut(0, 0, n, n);
            for j in 0..n {
                for i in 0..n {
                    lu[(i, j)] = d.values[j * n + i];
                }
            }
            dense_factor::lu_in_place(lu, &mut d.perm, &mut d.perm_inv, Par::Seq, MemStack::new(&mut self.mem), Default::default());
            return Ok(());
        }
        self.symbolic
            .factorize_numeric_lu(&mut self.numeric, self.mat.as_ref(), Par::Seq, MemStack::new(&mut self.mem), Default::default())
            .map(|_| ())
            .map_err(|e| format!("LU factorization failed: {e:?}"))
    }

    /// Solves with the last factorization, in place.
    pub fn solve(&mut self, x: &mut [f64]) {
        for (i, v) in x.iter().enumerate() {
            self.rhs[(i, 0)] = *v;
        }
        if let Some(d) = self.dense.as_ref() {
            let n = self.n;
            let lu = d.lu.as_ref().submatrix(0, 0, n, n);
            let perm = faer::perm::PermRef::new_checked(&d.perm, &d.perm_inv, n);
            dense_solve::solve_in_place_with_conj(lu, lu, perm, Conj::No, self.rhs.as_mut(), Par::Seq, MemStack::new(&mut self.mem));
            for (i, v) in x.iter_mut().enumerate() {
                *v = self.rhs[(i, 0)];
            }
            return;
        }
        let lu = faer::sparse::linalg::lu::LuRef::new_unchecked(&self.symbolic, &self.numeric);
        lu.solve_in_place_with_conj(Conj::No, self.rhs.as_mut(), Par::Seq, MemStack::new(&mut self.mem));
        for (i, v) in x.iter_mut().enumerate() {
            *v = self.rhs[(i, 0)];
        }
    }
}
