//! A reduced body's frame update through its FE nodes: y = A w, every node's maps (`frame::RatesMap`,
//! the exact map of the rotation rates and the first-order shift), w' = P y' (`Basis::projector`).

use super::Basis;
use crate::dense::PaddedMat;
use faer::Mat;
use nalgebra::Vector3;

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


/// A and P stored for `PaddedMat`'s products, and the projected rigid shifts.
#[derive(Debug, Clone)]
pub struct NodalRoute {
    pub a: PaddedMat,
    /// The FE DOF that P's leading rows select: a joined boundary coordinate is the nodal value
    /// itself (w_b = y_b, `interface_preserving_projector`), so those rows of P are unit rows, to
    /// 1e-12; read as such, they cost nothing (12 of the 15 rows of the paper's fixed-fixed body).
    selected: Vec<usize>,
    /// P's other rows.
    p_rest: PaddedMat,
    /// P ρ for the six unit rigid shifts ρ (translation e_a; rotation Δθ = e_a about the frame
    /// origin, which moves node s3 e3 by e_a × s3 e3 and turns it by e_a), when P A = I to 1e-12.
    /// The displacements then come back as z' = P (A z − ρ) = z − P ρ without a product with P.
    rigid: Option<[Vec<f64>; 6]>,
}

impl NodalRoute {
    pub fn new(basis: &Basis, node_s3: &[f64]) -> Self {
        let [p_t, p_s, p_phi] = projected_fields(&basis.projector, node_s3);
        let n = basis.a.ncols();
        let rigid = (left_inverse_defect(&basis.a, &basis.projector) <= 1e-12).then(|| {
            // P R_1 = p_phi1 − p_s2, P R_2 = p_phi2 + p_s1, P R_3 = p_phi3 (e_1 × e3 = −e2, e_2 × e3 = e1).
            let rot = |a: usize| -> Vec<f64> {
                (0..n)
                    .map(|i| {
                        p_phi[a][i]
                            + if a == 0 {
                                -p_s[1][i]
                            } else if a == 1 {
                                p_s[0][i]
                            } else {
                                0.0
                            }
                    })
                    .collect()
            };
            [p_t[0].clone(), p_t[1].clone(), p_t[2].clone(), rot(0), rot(1), rot(2)]
        });
        let p = &basis.projector;
        let unit_row = |i: usize, d: usize| (0..p.ncols()).all(|j| (p[(i, j)] - if j == d { 1.0 } else { 0.0 }).abs() <= 1e-12);
        let selected: Vec<usize> = basis.boundary.iter().enumerate().take_while(|&(i, &d)| unit_row(i, d)).map(|(_, &d)| d).collect();
        let p_rest = PaddedMat::from_faer(p.subrows(selected.len(), n - selected.len()));
        NodalRoute { a: PaddedMat::from_faer(basis.a.as_ref()), selected, p_rest, rigid }
    }

    /// How many of P's leading rows `project` reads as selections of nodal values.
    pub fn selected(&self) -> usize {
        self.selected.len()
    }

    /// Entries of the work storage `project` needs for C columns.
    pub fn work_len(&self, columns: usize) -> usize {
        columns * self.p_rest.ld()
    }

    /// out_c = P o_c for FE nodal columns o_c (`a.ld()` entries or more, the padding finite): the
    /// selected coordinates read from o_c, the rest by the product with P's other rows into `work`.
    ///
    /// # Panics
    /// If work holds fewer than `work_len(C)` entries or an out_c fewer than the reduced size.
    pub fn project<const C: usize>(&self, o: [&[f64]; C], out: [&mut [f64]; C], work: &mut [f64]) {
        let (sel, ld) = (self.selected.len(), self.p_rest.ld());
        self.p_rest.mul_cols(o, &mut work[..C * ld]);
        for (c, x) in out.into_iter().enumerate() {
            for (xi, &d) in x[..sel].iter_mut().zip(&self.selected) {
                *xi = o[c][d];
            }
            let rest = self.p_rest.rows();
            x[sel..sel + rest].copy_from_slice(&work[c * ld..c * ld + rest]);
        }
    }

    /// Whether `shift` holds: P A = I, so that P takes a rigid shift of the nodes back exactly.
    pub fn shifts_exactly(&self) -> bool {
        self.rigid.is_some()
    }

    /// z −= P ρ for the shift ρ (u' = u − shift − Δθ × s, φ' = φ − Δθ).
    ///
    /// # Panics
    /// Unless `shifts_exactly` (the displacements must then be projected from the nodes).
    pub fn shift(&self, shift: &Vector3<f64>, dtheta: &Vector3<f64>, z: &mut [f64]) {
        let r = self.rigid.as_ref().expect("P A = I");
        let c = [shift[0], shift[1], shift[2], dtheta[0], dtheta[1], dtheta[2]];
        for (i, zi) in z.iter_mut().enumerate() {
            *zi -= c[0] * r[0][i] + c[1] * r[1][i] + c[2] * r[2][i] + c[3] * r[3][i] + c[4] * r[4][i] + c[5] * r[5][i];
        }
    }
}
