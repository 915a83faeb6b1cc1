//! Modal analysis of the assembled, constrained model: fixed-base frequencies with the stiffness of
//! Eq. 56, K = Ke + Kg(Ωn) + D(ωn), ωn = [Ωn, 0, 0], in the null space of the constraint gradients.

use crate::assembly::{End, HubPose, Model};
use crate::frame::Frame;
use crate::modal;
use faer::Mat;
use nalgebra::Vector3;

/// The constraint gradient B (n_c × n_dof) at frames and coordinates z (Eqs. 16, 19).
pub fn constraint_jacobian(model: &Model, frames: &[Frame], z: &[f64], hub: &HubPose) -> Mat<f64> {
    let mut b = Mat::zeros(model.n_constraints(), model.n_dof());
    for i in 0..model.n_constraints() {
        let e = model.eval_row(i, frames, z, hub);
        for (end, g) in e.grads.iter() {
            let Some(End { body, at_b }) = *end else { continue };
            let o = model.observer(End { body, at_b });
            let off = model.offsets[body];
            for (c, row) in g.iter().zip(o.rows.iter()) {
                for &(j, v) in row {
                    b[(i, off + j)] += c * v;
                }
            }
        }
    }
    b
}

/// An orthonormal basis of the null space of b (columns), by SVD.
pub fn null_space(b: &Mat<f64>) -> Mat<f64> {
    let (m, n) = (b.nrows(), b.ncols());
    if m == 0 {
        return Mat::identity(n, n);
    }
    let svd = b.svd().expect("SVD of the constraint gradient");
    let s = svd.S();
    let tol = 1e-10 * (0..m.min(n)).map(|i| s[i].abs()).fold(0.0, f64::max);
    let rank = (0..m.min(n)).filter(|&i| s[i].abs() > tol).count();
    let v = svd.V();
    Mat::from_fn(n, n - rank, |i, j| v[(i, rank + j)])
}

/// Block-diagonal K and M of Eq. 56 for every body spinning at ω = [Ω, 0, 0] (moving components).
pub fn eq56_matrices(model: &Model, omega: f64, geometric_stiffness: bool) -> (Mat<f64>, Mat<f64>) {
    eq56_matrices_at(model, &vec![Vector3::new(omega, 0.0, 0.0); model.bodies.len()], geometric_stiffness)
}

/// Block-diagonal K and M of Eq. 56 with body k spinning at w[k] (moving components): Kg at
/// Ω² = w1² + w2² (Eq. 9; cos² β Ω² for a blade coned by β), D(w).
pub fn eq56_matrices_at(model: &Model, w: &[Vector3<f64>], geometric_stiffness: bool) -> (Mat<f64>, Mat<f64>) {
    let n = model.n_dof();
    let (mut k, mut m) = (Mat::zeros(n, n), Mat::zeros(n, n));
    for (i, b) in model.bodies.iter().enumerate() {
        let off = model.offsets[i];
        let (d, s) = crate::substructure::Substructure::centrifugal_softening_terms(&w[i]);
        let kg = if geometric_stiffness { w[i][0] * w[i][0] + w[i][1] * w[i][1] } else { 0.0 };
        let mut kk = b.ke.clone();
        kk.set_lincomb(&[(1.0, &b.ke), (kg, &b.kg_unit), (d[0], &b.s_diag[0]), (d[1], &b.s_diag[1]), (d[2], &b.s_diag[2]), (s[0], &b.s_sym[0]), (s[1], &b.s_sym[1]), (s[2], &b.s_sym[2])]);
        kk.for_each(|r, c, v| k[(off + r, off + c)] += v);
        b.mass.for_each(|r, c, v| m[(off + r, off + c)] += v);
    }
    (k, m)
}

/// Circular frequencies (ascending) and mode shapes (columns, in the model's coordinates, M-orthonormal)
/// of the constrained model with the Eq. 56 stiffness at rotor speed Ω about the hub's x1. The frames
/// give the constraint geometry (the undeformed configuration with z = 0) and each body's spin,
/// ω = Rᵀ (Ω R_hub ē1) in its components (Ω ē1 for frames aligned with the hub; coned or pitched
/// frames see it turned).
pub fn fixed_base_modes(model: &Model, frames: &[Frame], hub: &HubPose, omega: f64, geometric_stiffness: bool) -> Result<(Vec<f64>, Mat<f64>), String> {
    let z = vec![0.0; model.n_dof()];
    let b = constraint_jacobian(model, frames, &z, hub);
    let zb = null_space(&b);
    let axis = hub.r * Vector3::x() * omega;
    let w: Vec<Vector3<f64>> = frames.iter().map(|f| f.r.transpose() * axis).collect();
    let (k, m) = eq56_matrices_at(model, &w, geometric_stiffness);
    let kr = zb.transpose() * &k * &zb;
    let mr = zb.transpose() * &m * &zb;
    let (vals, vecs) = modal::generalized_eigen(&kr, &mr)?;
    Ok((vals.into_iter().map(|l| l.max(0.0).sqrt()).collect(), &zb * &vecs))
}
