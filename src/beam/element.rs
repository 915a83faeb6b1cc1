//! The 12-DOF 3D Bernoulli-Euler beam element of Eq. 7: bar, St. Venant torsion and bending in the
//! principal axes, rotated by the pretwist.
//!
//! DOF order (Eq. 7): node a (u1, u2, u3, φ1, φ2, φ3), then node b. Bending uses Hermite shape
//! functions with φ2 = du1/dx3 and φ1 = −du2/dx3; u3 and φ3 are linear.

use nalgebra::{SMatrix, SVector};

pub type Mat12 = SMatrix<f64, 12, 12>;
pub type Mat3x12 = SMatrix<f64, 3, 12>;
pub type Mat2x12 = SMatrix<f64, 2, 12>;

/// Cross-section properties of one (prismatic) element.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// Mass per length μ = ρA, kg/m.
    pub mu: f64,
    /// Axial stiffness EA, N.
    pub ea: f64,
    /// Edgewise bending stiffness E I1' (resists u2'), N m².
    pub ei1: f64,
    /// Flapwise bending stiffness E I2' (resists u1'), N m².
    pub ei2: f64,
    /// Torsional stiffness G K, N m².
    pub gk: f64,
    /// Pretwist φ, rad: the principal axes are e1' = (cos φ, −sin φ, 0), e2' = (sin φ, cos φ, 0).
    pub twist: f64,
    /// Torsional mass moment per length ρ (I1' + I2'), kg m.
    pub rho_ip: f64,
}

/// 5-point Gauss-Legendre rule on [0, 1]: exact for polynomials up to degree 9.
pub const GAUSS5: [(f64, f64); 5] = [
    (0.046_910_077_030_668_004, 0.118_463_442_528_094_54),
    (0.230_765_344_947_158_45, 0.239_314_335_249_683_23),
    (0.5, 0.284_444_444_444_444_46),
    (0.769_234_655_052_841_6, 0.239_314_335_249_683_23),
    (0.953_089_922_969_332, 0.118_463_442_528_094_54),
];

/// Hermite and linear shape functions (N1..N6 of Eq. 7) at ξ for an element of length l.
fn shape(xi: f64, l: f64) -> [f64; 6] {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    [1.0 - xi, 2.0 * x3 - 3.0 * x2 + 1.0, (x3 - 2.0 * x2 + xi) * l, xi, -2.0 * x3 + 3.0 * x2, (x3 - x2) * l]
}

/// d/dx3 of N1..N6.
fn shape_dx(xi: f64, l: f64) -> [f64; 6] {
    let x2 = xi * xi;
    [-1.0 / l, (6.0 * x2 - 6.0 * xi) / l, 3.0 * x2 - 4.0 * xi + 1.0, 1.0 / l, (-6.0 * x2 + 6.0 * xi) / l, 3.0 * x2 - 2.0 * xi]
}

/// d²/dx3² of the Hermite functions N2, N3, N5, N6.
fn shape_dxx(xi: f64, l: f64) -> [f64; 4] {
    [(12.0 * xi - 6.0) / (l * l), (6.0 * xi - 4.0) / l, (-12.0 * xi + 6.0) / (l * l), (6.0 * xi - 2.0) / l]
}

/// Fills the two transverse rows of a Hermite-interpolated field from the four Hermite values
/// h = [h_a, h'_a, h_b, h'_b] (displacement, slope at a and b): row 0 is u1 (slope φ2), row 1 is u2 (slope −φ1).
fn hermite_rows(h: [f64; 4]) -> Mat2x12 {
    let mut n = Mat2x12::zeros();
    n[(0, 0)] = h[0];
    n[(0, 4)] = h[1];
    n[(0, 6)] = h[2];
    n[(0, 10)] = h[3];
    n[(1, 1)] = h[0];
    n[(1, 3)] = -h[1];
    n[(1, 7)] = h[2];
    n[(1, 9)] = -h[3];
    n
}

/// Displacement interpolation N(ξ) of Eq. 7, u = N y (3 × 12).
pub fn shape_matrix(xi: f64, l: f64) -> Mat3x12 {
    let s = shape(xi, l);
    let mut n = Mat3x12::zeros();
    n.fixed_view_mut::<2, 12>(0, 0).copy_from(&hermite_rows([s[1], s[2], s[4], s[5]]));
    n[(2, 2)] = s[0];
    n[(2, 8)] = s[3];
    n
}

/// Transverse-displacement slopes dN_g/dx3 (the first two rows of N differentiated, Eq. 9).
pub fn transverse_slope_matrix(xi: f64, l: f64) -> Mat2x12 {
    let d = shape_dx(xi, l);
    hermite_rows([d[1], d[2], d[4], d[5]])
}

/// Rotation interpolation P(ξ), φ = P y: φ1 = −du2/dx3, φ2 = du1/dx3 (compatible with the Hermite
/// fields), φ3 linear (3 × 12).
pub fn rotation_matrix(xi: f64, l: f64) -> Mat3x12 {
    let g = transverse_slope_matrix(xi, l);
    let mut p = Mat3x12::zeros();
    for c in 0..12 {
        p[(0, c)] = -g[(1, c)];
        p[(1, c)] = g[(0, c)];
    }
    p[(2, 5)] = 1.0 - xi;
    p[(2, 11)] = xi;
    p
}

/// The pretwist rotation T = blockdiag(R, R, R, R), R = [[c, −s, 0], [s, c, 0], [0, 0, 1]]: y' = T y.
pub fn twist_transform(phi: f64) -> Mat12 {
    let (s, c) = phi.sin_cos();
    let mut t = Mat12::zeros();
    for b in 0..4 {
        let o = 3 * b;
        t[(o, o)] = c;
        t[(o, o + 1)] = -s;
        t[(o + 1, o)] = s;
        t[(o + 1, o + 1)] = c;
        t[(o + 2, o + 2)] = 1.0;
    }
    t
}

/// Elastic stiffness Ke of one element (bar, St. Venant torsion, bending in the principal axes),
/// rotated by the pretwist: Ke = Tᵀ Ke' T.
pub fn elastic_stiffness(sec: &Section, l: f64) -> Mat12 {
    let mut kp = Mat12::zeros();
    for &(xi, w) in &GAUSS5 {
        let dd = shape_dxx(xi, l);
        // Curvatures of u1' (resisted by E I2') and u2' (resisted by E I1').
        let b = hermite_rows(dd);
        let b1 = b.row(0);
        let b2 = b.row(1);
        kp += (b1.transpose() * b1 * sec.ei2 + b2.transpose() * b2 * sec.ei1) * (w * l);
        let d = shape_dx(xi, l);
        let mut ax = SVector::<f64, 12>::zeros();
        ax[2] = d[0];
        ax[8] = d[3];
        let mut tw = SVector::<f64, 12>::zeros();
        tw[5] = d[0];
        tw[11] = d[3];
        kp += (ax * ax.transpose() * sec.ea + tw * tw.transpose() * sec.gk) * (w * l);
    }
    let t = twist_transform(sec.twist);
    t.transpose() * kp * t
}

/// Translational consistent-mass integrals of one element, S_pq = ∫ μ N_pᵀ N_q dx3 for the rows p, q
/// of N (Eq. 10). `s[p][q]` for p, q in 0..3.
pub fn mass_integrals(mu: f64, l: f64) -> [[Mat12; 3]; 3] {
    let mut s = [[Mat12::zeros(); 3]; 3];
    for &(xi, w) in &GAUSS5 {
        let n = shape_matrix(xi, l);
        for p in 0..3 {
            for q in 0..3 {
                s[p][q] += n.row(p).transpose() * n.row(q) * (mu * w * l);
            }
        }
    }
    s
}

/// Torsional inertia ∫ ρ(I1'+I2') N_φ3ᵀ N_φ3 dx3 with linear N_φ3. This is an addition to Eq. 10,
/// which leaves φ3 massless: without it St. Venant torsion would have no inertia.
pub fn torsional_mass(rho_ip: f64, l: f64) -> Mat12 {
    let mut m = Mat12::zeros();
    let c = rho_ip * l / 6.0;
    m[(5, 5)] = 2.0 * c;
    m[(11, 11)] = 2.0 * c;
    m[(5, 11)] = c;
    m[(11, 5)] = c;
    m
}

/// Geometric stiffness of Eq. 9 for Ω = 1: ∫ Q3(x3) dN_gᵀ/dx3 dN_g/dx3 dx3, with the axial force
/// Q3 given as a function of ξ (it is quadratic in ξ for element-constant μ, so Gauss-5 is exact).
pub fn geometric_stiffness(l: f64, q3: impl Fn(f64) -> f64) -> Mat12 {
    let mut k = Mat12::zeros();
    for &(xi, w) in &GAUSS5 {
        let g = transverse_slope_matrix(xi, l);
        k += g.transpose() * g * (q3(xi) * w * l);
    }
    k
}
