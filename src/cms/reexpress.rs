//! A reduced body's state re-expressed in an updated frame without leaving the reduced coordinates.
//!
//! The frame update (Eqs. 41-54) maps every FE node's relative motion from the old frame to the new
//! one by the same affine maps (`frame::RatesMap` and the first-order shift of the displacements),
//! and the reduced state comes back by the projection w = P y (`Basis::projector`). Each map is a
//! 3 × 3 matrix C applied to one triple (translations or rotations) of every node, plus a field
//! that is the same at every node or grows with s3. So P (I ⊗ C) A = Σ_ab C_ab G_ab with the constant
//! G_ab = P (I ⊗ E_ab) A (E_ab takes component b of a triple to component a), and the fields project
//! to constant vectors: the re-expression costs O(n²) in the reduced size n, whatever the mesh. (Through
//! the FE nodal values, y = A w and back, it cost 2 · 3 · 6 (nodes) · n per body and update, which
//! was half of the reduced model's step at 2 x 40 elements.)

use crate::frame::RatesMap;
use crate::profile::ProfileMatrix;
use faer::Mat;
use nalgebra::{Matrix3, Vector3};

/// The constant operators of one reduced body, and work storage for the combined maps.
#[derive(Debug, Clone)]
pub struct Reexpression {
    /// G_ab on the translations, on the rotations, and on both (index 3a + b).
    g_t: Vec<ProfileMatrix>,
    g_r: Vec<ProfileMatrix>,
    g_tr: Vec<ProfileMatrix>,
    /// P applied to the fields: translation e_a at every node; translation s3 e_a; rotation e_a.
    p_t: [Vec<f64>; 3],
    p_s: [Vec<f64>; 3],
    p_phi: [Vec<f64>; 3],
    /// Work: the combined maps of ż' from z, of ż' from ż (= z̈' from z̈), of z̈' from z and from ż;
    /// and the old (z, ż, z̈).
    m: [ProfileMatrix; 4],
    old: Vec<f64>,
    /// P A when it is not the identity (to 1e-12): displacements then come back as P (A z − ρ)
    /// as through the FE nodes. A basis projector reproduces its own span, P A = I.
    pa: Option<ProfileMatrix>,
}

/// P applied to the nodal fields, each an n-vector: [translation e_a at every node; translation
/// s3 e_a; rotation e_a], a = 1, 2, 3.
pub(crate) fn projected_fields(p: &Mat<f64>, node_s3: &[f64]) -> [[Vec<f64>; 3]; 3] {
    let (n, nf) = (p.nrows(), p.ncols());
    let field = |f: &dyn Fn(usize, usize) -> f64| -> Vec<f64> { (0..n).map(|r| (0..nf).map(|i| p[(r, i)] * f(i / 6, i % 6)).sum()).collect() };
    [
        std::array::from_fn(|a| field(&|_, d| if d == a { 1.0 } else { 0.0 })),
        std::array::from_fn(|a| field(&|j, d| if d == a { node_s3[j] } else { 0.0 })),
        std::array::from_fn(|a| field(&|_, d| if d == 3 + a { 1.0 } else { 0.0 })),
    ]
}

/// max |P A − I|: zero (to round-off) for a projector onto span(A), which reproduces its own span.
pub(crate) fn left_inverse_defect(a: &Mat<f64>, p: &Mat<f64>) -> f64 {
    let (n, pa) = (a.ncols(), p * a);
    (0..n).flat_map(|i| (0..n).map(move |j| (i, j))).fold(0.0_f64, |m, (i, j)| m.max((pa[(i, j)] - if i == j { 1.0 } else { 0.0 }).abs()))
}

impl Reexpression {
    /// The operators for basis A (FE DOF × n, 6 per node, node j at s3 = j le) and projection P.
    pub fn new(a: &Mat<f64>, p: &Mat<f64>, node_s3: &[f64]) -> Self {
        let (nf, n) = (a.nrows(), a.ncols());
        assert_eq!(nf, 6 * node_s3.len());
        assert_eq!((p.nrows(), p.ncols()), (n, nf));
        // G = P S A with S the selection of component b into a (offsets o_a, o_b: 0 translations, 3 rotations).
        let g = |oa: usize, ob: usize, ia: usize, ib: usize| {
            let mut m = Mat::<f64>::zeros(n, n);
            for j in 0..node_s3.len() {
                let (ra, rb) = (6 * j + oa + ia, 6 * j + ob + ib);
                for c in 0..n {
                    let x = a[(rb, c)];
                    if x != 0.0 {
                        for r in 0..n {
                            m[(r, c)] += p[(r, ra)] * x;
                        }
                    }
                }
            }
            m
        };
        let mut g_t = Vec::with_capacity(9);
        let mut g_r = Vec::with_capacity(9);
        let mut g_tr = Vec::with_capacity(9);
        for ia in 0..3 {
            for ib in 0..3 {
                let (t, r) = (g(0, 0, ia, ib), g(3, 3, ia, ib));
                g_tr.push(ProfileMatrix::from_dense(&(&t + &r)));
                g_t.push(ProfileMatrix::from_dense(&t));
                g_r.push(ProfileMatrix::from_dense(&r));
            }
        }
        let [p_t, p_s, p_phi] = projected_fields(p, node_s3);
        let m = std::array::from_fn(|_| ProfileMatrix::dense_zeros(n));
        let pa = (left_inverse_defect(a, p) > 1e-12).then(|| ProfileMatrix::from_dense(&(p * a)));
        Reexpression { g_t, g_r, g_tr, p_t, p_s, p_phi, m, old: Vec::with_capacity(3 * n), pa }
    }

    /// Re-expresses (z, ż, z̈) of the body in the new frame, in place: z' = z − P ρ for the rigid
    /// shift ρ (u' = u − shift − Δθ × s, φ' = φ − Δθ), and ż', z̈' by `map` (the FE route's
    /// `RatesMap::apply` at every node, projected).
    pub fn apply(&mut self, map: &RatesMap, shift: &Vector3<f64>, dtheta: &Vector3<f64>, z: &mut [f64], zd: &mut [f64], zdd: &mut [f64]) {
        let coef = |c: &Matrix3<f64>, k: usize| c[(k / 3, k % 3)];
        let lincomb = |out: &mut ProfileMatrix, parts: &[(&Matrix3<f64>, &[ProfileMatrix])]| {
            // At most 18 terms, on the stack.
            let mut terms: [(f64, &ProfileMatrix); 18] = [(0.0, &parts[0].1[0]); 18];
            let mut k = 0;
            for (c, g) in parts {
                for (i, gi) in g.iter().enumerate() {
                    terms[k] = (coef(c, i), gi);
                    k += 1;
                }
            }
            out.set_lincomb(&terms[..k]);
        };
        let [m_wz, m_ww, m_az, m_aw] = &mut self.m;
        lincomb(m_wz, &[(&map.bx, &self.g_t)]);
        lincomb(m_ww, &[(&map.q, &self.g_tr)]);
        lincomb(m_az, &[(&map.cx, &self.g_t)]);
        let cxd = 2.0 * map.bx;
        lincomb(m_aw, &[(&cxd, &self.g_t), (&map.bx, &self.g_r)]);
        let n = z.len();
        let old = &mut self.old;
        old.clear();
        old.extend_from_slice(z);
        old.extend_from_slice(zd);
        old.extend_from_slice(zdd);
        let (z0, rest) = old.split_at(n);
        let (zd0, zdd0) = rest.split_at(n);
        for i in 0..n {
            let (pt, ps, pp) = (|c: usize| self.p_t[c][i], |c: usize| self.p_s[c][i], |c: usize| self.p_phi[c][i]);
            // The fields: ż' gets cv (a translation), bx s = s3 bx e3 and cp (a rotation); z̈' ca,
            // cx s and cpp. The shift's rotation Δθ moves the nodes by Δθ × s3 e3 and turns them by
            // Δθ: P R_1 = p_phi1 − p_s2, P R_2 = p_phi2 + p_s1, P R_3 = p_phi3.
            let (mut v, mut a, mut rho) = (0.0, 0.0, 0.0);
            for c in 0..3 {
                v += map.cv[c] * pt(c) + map.bx[(c, 2)] * ps(c) + map.cp[c] * pp(c);
                a += map.ca[c] * pt(c) + map.cx[(c, 2)] * ps(c) + map.cpp[c] * pp(c);
                rho += shift[c] * pt(c);
            }
            rho += dtheta[0] * (pp(0) - ps(1)) + dtheta[1] * (pp(1) + ps(0)) + dtheta[2] * pp(2);
            z[i] = if self.pa.is_some() { -rho } else { z[i] - rho };
            zd[i] = v;
            zdd[i] = a;
        }
        // ż' += M_wz z + M_ww ż; z̈' += M_az z + M_aw ż + M_ww z̈ (from the old values).
        if let Some(pa) = &self.pa {
            pa.mul_add(1.0, z0, z);
        }
        ProfileMatrix::mul_add2(1.0, (m_wz, z0), (m_ww, zd0), zd);
        ProfileMatrix::mul_add3(1.0, (m_az, z0), (m_aw, zd0), (m_ww, zdd0), zdd);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frame::{Frame, NodeMotion, rodrigues};
    use faer::linalg::solvers::Solve;

    /// Against the FE route (y = A w, every node's motion mapped by `RatesMap::apply` and the
    /// first-order shift, projected back by P), for arbitrary A, P, state and frames: the two are
    /// the same linear algebra, so they agree to round-off (1e-12 of the values' size).
    #[test]
    fn equals_the_route_through_the_fe_nodes() {
        let nodes = 7;
        let (nf, n) = (6 * nodes, 11);
        let le = 2.2;
        let node_s3: Vec<f64> = (0..nodes).map(|j| j as f64 * le).collect();
        let val = |i: usize, j: usize, k: f64| ((i * 31 + j * 17) as f64 * 0.37 + k).sin();
        let a = Mat::from_fn(nf, n, |i, j| val(i, j, 0.1));
        // A general P, and a left inverse of A (P A = I, as a basis projector is).
        let general = Mat::from_fn(n, nf, |i, j| 0.1 * val(i, j, 0.7));
        let left = (a.transpose() * &a).full_piv_lu().solve(a.transpose());
        for p in [general, left] {
            check(&a, &p, &node_s3);
        }
    }

    fn check(a: &Mat<f64>, p: &Mat<f64>, node_s3: &[f64]) {
        let (nf, n, nodes) = (a.nrows(), a.ncols(), node_s3.len());
        let val = |i: usize, j: usize, k: f64| ((i * 31 + j * 17) as f64 * 0.37 + k).sin();
        let w: [Vec<f64>; 3] = std::array::from_fn(|c| (0..n).map(|i| 1e-2 * val(i, c, 1.3)).collect());
        let frame = |k: f64| Frame {
            xc: Vector3::new(0.3 * k, -0.2, 0.1 + k),
            vc: Vector3::new(1.0, 2.0 * k, -0.5),
            ac: Vector3::new(-0.3, 0.4, 0.2 * k),
            r: rodrigues(&Vector3::new(0.2 * k, -0.1, 0.3)),
            omega: Vector3::new(0.5, -0.2 * k, 1.1),
            alpha: Vector3::new(0.1 * k, 0.3, -0.2),
        };
        let (old, new) = (frame(1.0), frame(1.3));
        let map = old.rates_map(&new);
        let (shift, dtheta) = (Vector3::new(1e-3, -2e-3, 5e-4), Vector3::new(2e-4, -1e-4, 3e-4));
        // FE route.
        let y: Vec<Vec<f64>> = w.iter().map(|x| (0..nf).map(|i| (0..n).map(|j| a[(i, j)] * x[j]).sum()).collect()).collect();
        let mut y2 = vec![vec![0.0; nf]; 3];
        for j in 0..nodes {
            let v3 = |c: usize, o: usize| Vector3::new(y[c][6 * j + o], y[c][6 * j + o + 1], y[c][6 * j + o + 2]);
            let sv = Vector3::new(0.0, 0.0, node_s3[j]);
            let m = NodeMotion { x: sv + v3(0, 0), xd: v3(1, 0), xdd: v3(2, 0), phi: v3(0, 3), phid: v3(1, 3), phidd: v3(2, 3) };
            let [xd2, xdd2, phid2, phidd2] = map.apply(&m);
            let u = m.x - sv - shift - dtheta.cross(&sv);
            let phi = m.phi - dtheta;
            for c in 0..3 {
                let vals = [(u[c], phi[c]), (xd2[c], phid2[c]), (xdd2[c], phidd2[c])];
                for (col, (t, r)) in vals.iter().enumerate() {
                    y2[col][6 * j + c] = *t;
                    y2[col][6 * j + 3 + c] = *r;
                }
            }
        }
        let want: Vec<Vec<f64>> = y2.iter().map(|x| (0..n).map(|i| (0..nf).map(|j| p[(i, j)] * x[j]).sum()).collect()).collect();
        // Reduced route.
        let mut re = Reexpression::new(a, p, node_s3);
        let (mut z, mut zd, mut zdd) = (w[0].clone(), w[1].clone(), w[2].clone());
        re.apply(&map, &shift, &dtheta, &mut z, &mut zd, &mut zdd);
        for (got, want) in [&z, &zd, &zdd].into_iter().zip(&want) {
            let scale = want.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            for (g, w) in got.iter().zip(want) {
                assert!((g - w).abs() <= 1e-12 * scale, "{g} vs {w} (scale {scale})");
            }
        }
    }
}
