//! Symmetric generalized eigenproblems (K − ω² M) φ = 0 (Eqs. 26, 56), by faer.

use faer::linalg::triangular_solve;
use faer::{Mat, Par, Side};

/// Eigenvalues ω² in ascending order and M-orthonormal eigenvectors (columns) of the symmetric pencil
/// (K, M), M positive definite. K is symmetrized as ½(K + Kᵀ).
pub fn generalized_eigen(k: &Mat<f64>, m: &Mat<f64>) -> Result<(Vec<f64>, Mat<f64>), String> {
    let n = k.nrows();
    let llt = m.llt(Side::Lower).map_err(|e| format!("mass matrix is not positive definite: {e:?}"))?;
    let l = llt.L();
    // A = L⁻¹ K L⁻ᵀ
    let mut a = Mat::from_fn(n, n, |i, j| 0.5 * (k[(i, j)] + k[(j, i)]));
    triangular_solve::solve_lower_triangular_in_place(l, a.as_mut(), Par::Seq);
    let mut at = a.transpose().to_owned();
    triangular_solve::solve_lower_triangular_in_place(l, at.as_mut(), Par::Seq);
    let a = Mat::from_fn(n, n, |i, j| 0.5 * (at[(i, j)] + at[(j, i)]));
    let evd = a.self_adjoint_eigen(Side::Lower).map_err(|e| format!("eigensolver failed: {e:?}"))?;
    let s = evd.S();
    let vals: Vec<f64> = (0..n).map(|i| s[i]).collect();
    // φ = L⁻ᵀ u
    let mut v = evd.U().to_owned();
    triangular_solve::solve_upper_triangular_in_place(l.transpose(), v.as_mut(), Par::Seq);
    Ok((vals, v))
}

/// Circular frequencies √max(λ, 0) of the pencil (K, M).
pub fn frequencies(k: &Mat<f64>, m: &Mat<f64>) -> Result<Vec<f64>, String> {
    Ok(generalized_eigen(k, m)?.0.into_iter().map(|l| l.max(0.0).sqrt()).collect())
}

/// The submatrix on the kept indices.
pub fn restrict(a: &Mat<f64>, keep: &[usize]) -> Mat<f64> {
    Mat::from_fn(keep.len(), keep.len(), |i, j| a[(keep[i], keep[j])])
}
