//! One substructure: its FE (or reduced) matrices and the constant inertia integrals from which the
//! frame-dependent terms of Eqs. 8-15 are formed for any ω and α without re-integrating.
//!
//! With N_p the p-th row of the displacement interpolation N (Eq. 7) and S_pq = ∫ μ N_pᵀ N_q dx3,
//! every matrix ∫ Nᵀ A N μ dx3 with a constant 3 × 3 matrix A is Σ_pq A_pq S_pq. The reference
//! position is s = (0, 0, s3), so every vector ∫ Nᵀ A s μ dx3 is Σ_p A_p3 ∫ μ s3 N_pᵀ dx3.

use crate::beam::element::{self, GAUSS5};
use crate::beam::table::BladeTable;
use crate::dense::PaddedMat;
use crate::profile::ProfileMatrix;
use nalgebra::{Matrix3, Vector3};

/// Sparse rows that read point values (u1, u2, u3, φ1, φ2, φ3) out of a generalized coordinate vector.
#[derive(Debug, Clone, PartialEq)]
pub struct Observer {
    /// The nonzero entries (column, value) of each row; their order is the assembly order.
    pub rows: [Vec<(usize, f64)>; 6],
    /// Each row as one contiguous run (first column, values with the gaps zero), for the kernels: a
    /// reduced body's rows are full, and reading them through the index list cost 4 % of its step.
    runs: [(usize, Vec<f64>); 6],
}

impl Observer {
    pub fn new(rows: [Vec<(usize, f64)>; 6]) -> Self {
        let runs = std::array::from_fn(|r| {
            let row = &rows[r];
            let lo = row.iter().map(|e| e.0).min().unwrap_or(0);
            let hi = row.iter().map(|e| e.0 + 1).max().unwrap_or(0);
            let mut v = vec![0.0; hi.saturating_sub(lo)];
            for &(j, x) in row {
                v[j - lo] += x;
            }
            (lo, v)
        });
        Observer { rows, runs }
    }
    /// Value of row r for coordinates x.
    #[inline]
    pub fn value(&self, r: usize, x: &[f64]) -> f64 {
        let (lo, v) = &self.runs[r];
        // A boundary node's rows are single entries (its own DOF, or a boundary coordinate of a
        // reduced body), read at once rather than through `dot`'s partial sums.
        if let [c] = v[..] {
            return c * x[*lo];
        }
        dot(v, &x[*lo..*lo + v.len()])
    }
    #[inline]
    pub fn displacement(&self, x: &[f64]) -> Vector3<f64> {
        Vector3::new(self.value(0, x), self.value(1, x), self.value(2, x))
    }
    #[inline]
    pub fn rotation(&self, x: &[f64]) -> Vector3<f64> {
        Vector3::new(self.value(3, x), self.value(4, x), self.value(5, x))
    }
    /// g += Σ_r c_r · row_r (the transpose applied to a 6-vector c).
    pub fn add_transpose(&self, c: &[f64; 6], g: &mut [f64]) {
        for (r, (lo, v)) in self.runs.iter().enumerate() {
            if c[r] != 0.0 {
                // A single entry (a boundary node's rows, as in `value`) at once.
                if let [x] = v[..] {
                    g[*lo] += c[r] * x;
                    continue;
                }
                for (gj, vj) in g[*lo..*lo + v.len()].iter_mut().zip(v) {
                    *gj += c[r] * vj;
                }
            }
        }
    }
    /// Observer of node k of an FE body (unit rows).
    pub fn fe_node(k: usize) -> Self {
        Observer::new(std::array::from_fn(|r| vec![(6 * k + r, 1.0)]))
    }
}

/// The FE mesh of a substructure, kept for recovering nodal values.
#[derive(Debug, Clone, PartialEq)]
pub struct FeMesh {
    /// Number of elements.
    pub elements: usize,
    /// Element length, m (the elements of a substructure are equal).
    pub le: f64,
}

impl FeMesh {
    pub fn nodes(&self) -> usize {
        self.elements + 1
    }
    pub fn dofs(&self) -> usize {
        6 * self.nodes()
    }
    /// Reference position s3 of node k.
    pub fn node_s3(&self, k: usize) -> f64 {
        k as f64 * self.le
    }
    /// Interpolation at s3: element index, ξ, and the 6 × 12 rows (N over P).
    pub fn point_rows(&self, s3: f64) -> (usize, [[f64; 12]; 6]) {
        let e = ((s3 / self.le).floor() as isize).clamp(0, self.elements as isize - 1) as usize;
        let xi = ((s3 - e as f64 * self.le) / self.le).clamp(0.0, 1.0);
        let n = element::shape_matrix(xi, self.le);
        let p = element::rotation_matrix(xi, self.le);
        let mut rows = [[0.0; 12]; 6];
        for c in 0..12 {
            for r in 0..3 {
                rows[r][c] = n[(r, c)];
                rows[3 + r][c] = p[(r, c)];
            }
        }
        (e, rows)
    }
    /// Observer of the FE coordinates at reference position s3.
    pub fn observer(&self, s3: f64) -> Observer {
        let (e, rows) = self.point_rows(s3);
        Observer::new(std::array::from_fn(|r| (0..12).filter(|&c| rows[r][c] != 0.0).map(|c| (6 * e + c, rows[r][c])).collect()))
    }
}

/// The constant model data of one substructure. For an FE body the coordinates are the nodal DOF y;
/// for a reduced body (Section 3) they are w, with y = A w, and every matrix here is projected.
#[derive(Debug, Clone, PartialEq)]
pub struct Substructure {
    /// Number of generalized coordinates.
    pub n: usize,
    /// Reference length, m (node B sits at s3 = length).
    pub length: f64,
    /// Blade radius of node A (distance from the blade root along the blade), m.
    pub root_radius: f64,
    /// Mass matrix M (Eq. 10) plus torsional inertia on φ3.
    pub mass: ProfileMatrix,
    /// Elastic stiffness Ke.
    pub ke: ProfileMatrix,
    /// Structural damping C0 (stiffness-proportional), or zero.
    pub c0: ProfileMatrix,
    /// Geometric stiffness Kg of Eq. 9 for Ω = 1.
    pub kg_unit: ProfileMatrix,
    /// S_pp = ∫ μ N_pᵀ N_p.
    pub s_diag: [ProfileMatrix; 3],
    /// S_pq + S_qp for (p, q) = (1,2), (1,3), (2,3).
    pub s_sym: [ProfileMatrix; 3],
    /// S_pq − S_qp for (p, q) = (1,2), (1,3), (2,3).
    pub s_skew: [ProfileMatrix; 3],
    /// Rows of M0 = ∫ N μ (Eq. 10): m0[p] = ∫ μ N_p.
    pub m0: [Vec<f64>; 3],
    /// sv[p] = ∫ μ s3 N_p (the J0, J2 integrals of Eq. 11).
    pub sv: [Vec<f64>; 3],
    /// ∫ ρ(I1'+I2') N_φ3: the torsional inertia's coupling to the frame's rotation about x3.
    pub tors: Vec<f64>,
    /// ∫ ρ(I1'+I2') dx3.
    pub tors_total: f64,
    /// m0, sv and tors as the rows of one matrix (`stack_moment_rows`), for `moments`.
    pub moment_rows: PaddedMat,
    /// ∫ μ, ∫ μ s3, ∫ μ s3².
    pub mass_total: f64,
    pub first_moment: f64,
    pub second_moment: f64,
    /// Observers of the boundary nodes A (s3 = 0) and B (s3 = length).
    pub node_a: Observer,
    pub node_b: Observer,
    /// The FE mesh behind the coordinates.
    pub mesh: FeMesh,
    /// For a reduced substructure, the basis y = A w.
    pub basis: Option<Box<crate::cms::Basis>>,
}

/// The mass integrals of a body state (y, ẏ) behind its kinetic energy and momenta (moving components).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Moments {
    /// ∫ μ (s + u) and ∫ μ u̇.
    pub mx: Vector3<f64>,
    pub mud: Vector3<f64>,
    /// ∫ μ s3 u and ∫ μ s3 u̇.
    pub svy: Vector3<f64>,
    pub svyd: Vector3<f64>,
    /// Q_pq = ∫ μ u_p u_q.
    pub q: Matrix3<f64>,
    /// c_pq = ∫ μ (u_p u̇_q − u_q u̇_p) for (p, q) = (1,2), (1,3), (2,3).
    pub c: [f64; 3],
    /// ∫ ρ(I1'+I2') φ̇3 and ẏᵀ M ẏ.
    pub tors_yd: f64,
    pub m_yd_yd: f64,
}

impl Moments {
    /// The same shape at rest (ẏ = 0).
    pub fn at_rest(&self) -> Moments {
        Moments { mud: Vector3::zeros(), svyd: Vector3::zeros(), c: [0.0; 3], tors_yd: 0.0, m_yd_yd: 0.0, ..*self }
    }
}

/// Index of the pair (p, q), p < q, in `s_sym` / `s_skew`.
pub const fn pair(p: usize, q: usize) -> usize {
    p + q - 1
}

impl Substructure {
    /// The FE model of the blade between radii `r0` and `r0 + elements·le`, with `elements` equal
    /// elements whose properties are taken at their midpoints. `outboard_q3` is the centrifugal axial
    /// force (Ω = 1) that the blade outboard of this substructure pulls with; `hub_radius` is the
    /// distance of the blade root from the rotation axis.
    pub fn fe(table: &BladeTable, r0: f64, elements: usize, le: f64, outboard_q3: f64, hub_radius: f64, damping: f64) -> Self {
        let mesh = FeMesh { elements, le };
        let nodes = mesh.nodes();
        let n = mesh.dofs();
        let z = || ProfileMatrix::beam_zeros(nodes);
        let (mut mass, mut ke, mut kg_unit) = (z(), z(), z());
        let mut s_diag = [z(), z(), z()];
        let mut s_sym = [z(), z(), z()];
        let mut s_skew = [z(), z(), z()];
        let mut m0 = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        let mut sv = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        let (mut mass_total, mut first_moment, mut second_moment) = (0.0, 0.0, 0.0);
        let mut tors = vec![0.0; n];
        let mut tors_total = 0.0;

        // Centrifugal axial force at the outer end of each element (Ω = 1), from the tip inwards.
        let sections: Vec<_> = (0..elements).map(|e| table.section_at(r0 + (e as f64 + 0.5) * le)).collect();
        let radius = |s3: f64| hub_radius + r0 + s3;
        let mut q_end = vec![0.0; elements];
        let mut acc = outboard_q3;
        for e in (0..elements).rev() {
            q_end[e] = acc;
            let (a, b) = (radius(e as f64 * le), radius((e + 1) as f64 * le));
            acc += sections[e].mu * 0.5 * (b * b - a * a);
        }

        for (e, sec) in sections.iter().enumerate() {
            let off = 6 * e;
            let xa = e as f64 * le;
            ke.add_block(off, &element::elastic_stiffness(sec, le));
            let s = element::mass_integrals(sec.mu, le);
            let mut m_e = element::torsional_mass(sec.rho_ip, le);
            for p in 0..3 {
                m_e += s[p][p];
                s_diag[p].add_block(off, &s[p][p]);
            }
            for (p, q) in [(0, 1), (0, 2), (1, 2)] {
                s_sym[pair(p, q)].add_block(off, &(s[p][q] + s[q][p]));
                s_skew[pair(p, q)].add_block(off, &(s[p][q] - s[q][p]));
            }
            mass.add_block(off, &m_e);
            tors[off + 5] += 0.5 * sec.rho_ip * le;
            tors[off + 11] += 0.5 * sec.rho_ip * le;
            tors_total += sec.rho_ip * le;
            let b = radius(xa + le);
            let (mu, qe) = (sec.mu, q_end[e]);
            kg_unit.add_block(off, &element::geometric_stiffness(le, |xi| {
                let x = radius(xa + xi * le);
                qe + mu * 0.5 * (b * b - x * x)
            }));
            for &(xi, w) in &GAUSS5 {
                let nm = element::shape_matrix(xi, le);
                let s3 = xa + xi * le;
                let dm = sec.mu * w * le;
                for p in 0..3 {
                    for c in 0..12 {
                        m0[p][off + c] += dm * nm[(p, c)];
                        sv[p][off + c] += dm * s3 * nm[(p, c)];
                    }
                }
                mass_total += dm;
                first_moment += dm * s3;
                second_moment += dm * s3 * s3;
            }
        }
        let mut c0 = z();
        c0.axpy(damping, &ke);
        let moment_rows = Substructure::stack_moment_rows(&m0, &sv, &tors);
        Substructure {
            n,
            length: elements as f64 * le,
            root_radius: r0,
            mass,
            ke,
            c0,
            kg_unit,
            s_diag,
            s_sym,
            s_skew,
            m0,
            sv,
            moment_rows,
            tors,
            tors_total,
            mass_total,
            first_moment,
            second_moment,
            node_a: Observer::fe_node(0),
            node_b: Observer::fe_node(elements),
            mesh,
            basis: None,
        }
    }

    /// Observer of the body's coordinates at reference position s3 (through A for a reduced body).
    pub fn point_observer(&self, s3: f64) -> Observer {
        let o = self.mesh.observer(s3);
        match &self.basis {
            Some(b) => crate::cms::project_observer(&o, &b.a),
            None => o,
        }
    }

    /// FE nodal values y = A w of coordinates x (a copy for an FE body).
    pub fn to_fe(&self, x: &[f64]) -> Vec<f64> {
        match &self.basis {
            Some(b) => (0..b.a.nrows()).map(|i| (0..b.a.ncols()).map(|j| b.a[(i, j)] * x[j]).sum()).collect(),
            None => x.to_vec(),
        }
    }

    /// Coordinates from FE nodal values, w = P y: M-orthogonal onto span(A) and exact at the joined
    /// nodes (`cms::interface_preserving_projector`); exact for y in the span of A.
    pub fn from_fe(&self, y: &[f64], out: &mut [f64]) {
        match &self.basis {
            Some(b) => {
                for (j, o) in out.iter_mut().enumerate() {
                    *o = (0..y.len()).map(|i| b.projector[(j, i)] * y[i]).sum();
                }
            }
            None => out.copy_from_slice(y),
        }
    }

    /// Centrifugal axial force (Ω = 1) that this substructure and everything outboard of it pull on
    /// its inboard end with, given what pulls on its outboard end.
    pub fn q3_at_root(table: &BladeTable, r0: f64, elements: usize, le: f64, outboard_q3: f64, hub_radius: f64) -> f64 {
        let mut acc = outboard_q3;
        for e in 0..elements {
            let mu = table.section_at(r0 + (e as f64 + 0.5) * le).mu;
            let (a, b) = (hub_radius + r0 + e as f64 * le, hub_radius + r0 + (e + 1) as f64 * le);
            acc += mu * 0.5 * (b * b - a * a);
        }
        acc
    }

    /// y^T S_pq x for any p, q in 0..3.
    pub fn s_quad(&self, p: usize, q: usize, y: &[f64], x: &[f64]) -> f64 {
        use std::cmp::Ordering::*;
        match p.cmp(&q) {
            Equal => self.s_diag[p].quad(y, x),
            Less => 0.5 * (self.s_sym[pair(p, q)].quad(y, x) + self.s_skew[pair(p, q)].quad(y, x)),
            Greater => 0.5 * (self.s_sym[pair(q, p)].quad(y, x) - self.s_skew[pair(q, p)].quad(y, x)),
        }
    }

    /// Gyroscopic matrix G = ∫ Nᵀ ω̃ N μ (Eq. 11), or Ġ with α in place of ω (Eq. 12), as the
    /// coefficients of the skew parts: G = −ω3 W12 + ω2 W13 − ω1 W23 (with W_pq = S_pq − S_qp).
    pub fn gyroscopic_terms(w: &Vector3<f64>) -> [f64; 3] {
        [-w[2], w[1], -w[0]]
    }

    /// Centrifugal softening D = ∫ Nᵀ ω̃ω̃ N μ (Eq. 10): coefficients of S11, S22, S33 and of the
    /// symmetric parts S12+S21, S13+S31, S23+S32.
    pub fn centrifugal_softening_terms(w: &Vector3<f64>) -> ([f64; 3], [f64; 3]) {
        let w2 = w.norm_squared();
        ([w[0] * w[0] - w2, w[1] * w[1] - w2, w[2] * w[2] - w2], [w[0] * w[1], w[0] * w[2], w[1] * w[2]])
    }

    /// Inertial load of Eq. 15 for the frame's a_c, ω, α (moving components) and gravity g
    /// (moving components): f = −M0ᵀ (a_c − g) − J̇0ᵀ + J2ᵀ, with
    /// −J̇0ᵀ + J2ᵀ = −Σ_p (α̃ + ω̃ω̃)_p3 ∫ μ s3 N_pᵀ. Adds into `f`.
    ///
    /// The torsional inertia added to M also feels the frame's angular acceleration about x3:
    /// −α3 ∫ ρ(I1'+I2') N_φ3, so that ρ(I1'+I2')(α3 + φ̈3) is the same in any frame.
    pub fn add_inertial_load(&self, ac: &Vector3<f64>, w: &Vector3<f64>, al: &Vector3<f64>, g: &Vector3<f64>, f: &mut [f64]) {
        let a = skew(al) + skew(w) * skew(w);
        // One pass over f with the stacked rows [m0; sv; tors] (`moment_rows`) against their seven
        // coefficients, instead of four passes over the vectors.
        let c = [g[0] - ac[0], g[1] - ac[1], g[2] - ac[2], -a[(0, 2)], -a[(1, 2)], -a[(2, 2)], -al[2]];
        self.moment_rows.add_transpose_mul8(&c, f);
    }

    /// ∫ μ x for x = s + u (moving components).
    pub fn first_moment_vec(&self, y: &[f64]) -> Vector3<f64> {
        Vector3::new(dot(&self.m0[0], y), dot(&self.m0[1], y), self.first_moment + dot(&self.m0[2], y))
    }

    /// [m0; sv; tors] stacked, 7 × n (`moment_rows`): the linear moments of a state are then one
    /// product with two columns, y and ẏ, instead of 13 dot products.
    pub fn stack_moment_rows(m0: &[Vec<f64>; 3], sv: &[Vec<f64>; 3], tors: &[f64]) -> PaddedMat {
        let rows: Vec<&[f64]> = m0.iter().chain(sv.iter()).map(|v| &v[..]).chain(std::iter::once(tors)).collect();
        PaddedMat::from_faer(faer::Mat::from_fn(rows.len(), tors.len(), |i, j| rows[i][j]).as_ref())
    }

    /// The mass integrals of a state (y, ẏ) that kinetic energy and momenta are formed from.
    pub fn moments(&self, y: &[f64], yd: &[f64]) -> Moments {
        // Rows 0-2 m0, 3-5 sv, 6 tors, for y (column 0) and ẏ (column 1), `ld` = 8 apart.
        let mut lin = [0.0; 16];
        let ld = self.moment_rows.ld();
        self.moment_rows.mul_cols([y, yd], &mut lin[..2 * ld]);
        let v3 = |i: usize| Vector3::new(lin[i], lin[i + 1], lin[i + 2]);
        let mut q = Matrix3::zeros();
        let diag = ProfileMatrix::quads3([&self.s_diag[0], &self.s_diag[1], &self.s_diag[2]], y, y);
        let sym = ProfileMatrix::quads3([&self.s_sym[0], &self.s_sym[1], &self.s_sym[2]], y, y);
        for p in 0..3 {
            q[(p, p)] = diag[p];
        }
        for (p, r) in [(0, 1), (0, 2), (1, 2)] {
            let v = 0.5 * sym[pair(p, r)];
            q[(p, r)] = v;
            q[(r, p)] = v;
        }
        Moments {
            mx: v3(0) + Vector3::new(0.0, 0.0, self.first_moment),
            mud: v3(ld),
            svy: v3(3),
            svyd: v3(ld + 3),
            q,
            c: ProfileMatrix::quads3([&self.s_skew[0], &self.s_skew[1], &self.s_skew[2]], y, yd),
            tors_yd: lin[ld + 6],
            m_yd_yd: self.mass.quad(yd, yd),
        }
    }

    /// Kinetic energy ½ ∫ μ |v|² with v = v_c + ω̃(s+u) + u̇ (Eq. 5), plus the torsional part
    /// ½ ∫ ρ(I1'+I2') (ω3 + φ̇3)², from the invariants alone.
    pub fn kinetic_energy(&self, vc: &Vector3<f64>, w: &Vector3<f64>, m: &Moments) -> f64 {
        let ww = skew(w) * skew(w);
        // ∫ μ |ω × x|² = −∫ μ xᵀ ω̃ω̃ x
        let mut xwwx = ww[(2, 2)] * self.second_moment;
        for p in 0..3 {
            xwwx += 2.0 * ww[(2, p)] * m.svy[p];
            for r in 0..3 {
                xwwx += ww[(p, r)] * m.q[(p, r)];
            }
        }
        // ∫ μ (ω × x)·u̇ = ∫ μ u̇ᵀ ω̃ (s + u); the u-part is Σ_{p<q} ω̃_pq ẏᵀ(S_pq − S_qp) y = −Σ ω̃_pq c_pq.
        let wt = skew(w);
        let mut wxu = 0.0;
        for p in 0..3 {
            wxu += wt[(p, 2)] * m.svyd[p];
        }
        for (p, r) in [(0, 1), (0, 2), (1, 2)] {
            wxu -= wt[(p, r)] * m.c[pair(p, r)];
        }
        let tors = w[2] * w[2] * self.tors_total + 2.0 * w[2] * m.tors_yd;
        let v2 = tors + self.mass_total * vc.norm_squared() + 2.0 * vc.dot(&w.cross(&m.mx)) + 2.0 * vc.dot(&m.mud) - xwwx + 2.0 * wxu + m.m_yd_yd;
        0.5 * v2
    }

    /// Linear momentum ∫ μ v and angular momentum ∫ μ x × v (plus the torsional ∫ ρ(I1'+I2')(ω3 + φ̇3) e3)
    /// about the frame origin, moving components.
    pub fn momenta(&self, vc: &Vector3<f64>, w: &Vector3<f64>, m: &Moments) -> (Vector3<f64>, Vector3<f64>) {
        let p_lin = self.mass_total * vc + w.cross(&m.mx) + m.mud;
        // J = ∫ μ (|x|² I − x xᵀ), with ∫ μ x xᵀ from the invariants.
        let mut xx = m.q;
        for p in 0..3 {
            xx[(2, p)] += m.svy[p];
            xx[(p, 2)] += m.svy[p];
        }
        xx[(2, 2)] += self.second_moment;
        let j = Matrix3::identity() * xx.trace() - xx;
        // ∫ μ x × u̇ = e3 × ∫ μ s3 u̇ + ∫ μ u × u̇, (u × u̇)_1 = c_23, (u × u̇)_2 = −c_13, (u × u̇)_3 = c_12.
        let c = &m.c;
        let uxud = Vector3::new(c[pair(1, 2)], -c[pair(0, 2)], c[pair(0, 1)]);
        let h = m.mx.cross(vc) + j * w + Vector3::z().cross(&m.svyd) + uxud + Vector3::new(0.0, 0.0, self.tors_total * w[2] + m.tors_yd);
        (p_lin, h)
    }
}

/// Σ a_i b_i over the shorter of the two, with four partial sums so that the compiler can keep the
/// products in SIMD lanes (a single running sum is a serial dependency chain).
#[inline]
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut acc = [0.0; 4];
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        for k in 0..4 {
            acc[k] += x[k] * y[k];
        }
    }
    let tail: f64 = ra.iter().zip(rb).map(|(x, y)| x * y).sum();
    (acc[0] + acc[2]) + (acc[1] + acc[3]) + tail
}

/// Spin matrix ṽ of Eq. 4, ṽ x = v × x.
pub fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v[2], v[1], v[2], 0.0, -v[0], -v[1], v[0], 0.0)
}
