//! Southwell: the first flap frequency of a slowly rotating uniform cantilever (hub radius 0) rises
//! as ω² = ω0² + K1 Ω², K1 = 1.193.
//!
//! Reference: the Southwell coefficient of the first flapwise mode of a uniform cantilever with zero
//! hub radius, K1 = 1.193 (Wright, Smith, Thresher & Wang, "Vibration modes of centrifugally stiffened
//! beams", J. Appl. Mech. 49 (1982), Table 1; also Bielawa, "Rotary Wing Structural Dynamics and
//! Aeroelasticity"). It is re-derived below as the Rayleigh quotient of the non-rotating mode under the
//! centrifugal tension, ∫ T φ'² / ∫ μ φ² with T(x) = μ Ω² (L² − x²) / 2.
//!
//! Geometry as in the paper: rotation about x1 with the blade along x3, so the flap displacement u1
//! lies along the rotation axis. Only Kg (Eq. 9) stiffens it; D (Eq. 10) with ω = [Ω, 0, 0] is
//! diag(0, −Ω², −Ω²) μ and softens u2 and u3 only.

use faer::Mat;
use flexblade::beam::{BladeTable, UniformBlade};
use flexblade::modal;
use flexblade::profile::ProfileMatrix;
use flexblade::substructure::Substructure;
use nalgebra::Vector3;

const ELEMENTS: usize = 20;

/// Edgewise twice as stiff in frequency as flapwise, so the lowest mode is the first flap mode.
fn blade() -> UniformBlade {
    UniformBlade { length: 10.0, area: 0.05, i1: 1.6e-3, i2: 4e-4, k: 1e-3, twist: 0.0, e: 3e10, g: 3e10 / 2.6, rho: 2000.0 }
}

/// D(ω) = Σ_pq (ω̃ω̃)_pq S_pq from the invariants (Eq. 10), as in tests/solver/reference.rs.
fn softening(b: &Substructure, w: Vector3<f64>) -> ProfileMatrix {
    let (d, s) = Substructure::centrifugal_softening_terms(&w);
    let mut out = b.mass.clone();
    out.set_lincomb(&[(d[0], &b.s_diag[0]), (d[1], &b.s_diag[1]), (d[2], &b.s_diag[2]), (s[0], &b.s_sym[0]), (s[1], &b.s_sym[1]), (s[2], &b.s_sym[2])]);
    out
}

/// Clamped-root circular frequencies and modes with K = Ke + Ω² Kg_unit + D([Ω, 0, 0]).
fn rotating_modes(b: &Substructure, omega: f64) -> (Vec<f64>, Mat<f64>) {
    let k = b.ke.to_dense() + b.kg_unit.to_dense() * faer::Scale(omega * omega) + softening(b, Vector3::new(omega, 0.0, 0.0)).to_dense();
    let keep: Vec<usize> = (6..b.n).collect();
    let (vals, vecs) = modal::generalized_eigen(&modal::restrict(&k, &keep), &modal::restrict(&b.mass.to_dense(), &keep)).unwrap();
    (vals.into_iter().map(|l| l.max(0.0).sqrt()).collect(), vecs)
}

/// Share of a mode's transverse displacement (sum of squares over the nodes) that is along u1.
fn flap_share(modes: &Mat<f64>, col: usize) -> f64 {
    let (mut u1, mut all) = (0.0, 0.0);
    for k in 0..ELEMENTS {
        let (a, b) = (modes[(6 * k, col)], modes[(6 * k + 1, col)]);
        u1 += a * a;
        all += a * a + b * b;
    }
    u1 / all
}

/// K1 as the Rayleigh quotient of the exact non-rotating first mode (L = 1, Ω = 1, μ = 1), by
/// composite Simpson with 2000 intervals (the integrand is smooth; error far below 1e-6).
fn southwell_rayleigh() -> f64 {
    let b = 1.875_104_068_711_961f64;
    let sig = (b.cosh() + b.cos()) / (b.sinh() + b.sin());
    let phi = |x: f64| (b * x).cosh() - (b * x).cos() - sig * ((b * x).sinh() - (b * x).sin());
    let dphi = |x: f64| b * ((b * x).sinh() + (b * x).sin() - sig * ((b * x).cosh() - (b * x).cos()));
    let n = 2000;
    let (mut num, mut den) = (0.0, 0.0);
    for i in 0..=n {
        let x = i as f64 / n as f64;
        let w = if i == 0 || i == n { 1.0 } else if i % 2 == 1 { 4.0 } else { 2.0 };
        num += w * 0.5 * (1.0 - x * x) * dphi(x).powi(2);
        den += w * phi(x).powi(2);
    }
    num / den
}

#[test]
fn southwell_constant_is_the_rayleigh_quotient() {
    let k1 = southwell_rayleigh();
    eprintln!("Rayleigh quotient of the non-rotating mode: K1 = {k1:.6}");
    // The published 1.193 is given to 4 digits.
    assert!((k1 - 1.193).abs() < 5e-4, "Rayleigh K1 = {k1}");
}

#[test]
fn first_flap_frequency_rises_with_the_southwell_coefficient() {
    let u = blade();
    let table = BladeTable::uniform(&u).unwrap();
    // Hub radius 0 and nothing outboard: Kg from the blade's own centrifugal pull.
    let b = Substructure::fe(&table, 0.0, ELEMENTS, u.length / ELEMENTS as f64, 0.0, 0.0, 0.0);
    let (f0, m0) = rotating_modes(&b, 0.0);
    let w0 = f0[0];
    assert!(flap_share(&m0, 0) > 1.0 - 1e-9, "the lowest non-rotating mode is not flapwise");
    // Slow rotation, Ω = 0.1 ω0: the next term of ω²(Ω²) changes the quotient by O((Ω/ω0)²) ≈ 1e-3.
    let omega = 0.1 * w0;
    let (f, m) = rotating_modes(&b, omega);
    assert!(flap_share(&m, 0) > 1.0 - 1e-9, "the lowest rotating mode is not flapwise");
    let k1 = (f[0] * f[0] - w0 * w0) / (omega * omega);
    eprintln!("ω0 = {w0:.6} rad/s, Ω = {omega:.6} rad/s, ω = {:.6} rad/s, (ω² − ω0²)/Ω² = {k1:.5} (Southwell 1.193)", f[0]);
    // 1%: the brief's tolerance; the FE (20 elements) and slow-rotation errors are each about 1e-3.
    assert!((k1 - 1.193).abs() < 0.01 * 1.193, "Southwell coefficient {k1} against 1.193");

    // Without Kg the flap mode must not stiffen at all (D leaves u1 alone): this isolates Eq. 9.
    let k_nokg = b.ke.to_dense() + softening(&b, Vector3::new(omega, 0.0, 0.0)).to_dense();
    let keep: Vec<usize> = (6..b.n).collect();
    let g = modal::frequencies(&modal::restrict(&k_nokg, &keep), &modal::restrict(&b.mass.to_dense(), &keep)).unwrap();
    assert!((g[0] - w0).abs() < 1e-9 * w0, "D alone changed the flap frequency: {} against {w0}", g[0]);
}

#[test]
fn first_edge_frequency_rises_with_southwell_minus_one() {
    // In-plane (edgewise, u2), D adds −μ Ω² to the Kg stiffening: ω² = ω0² + (K1 − 1) Ω², the classic
    // lead-lag result for a zero hub radius (same reference).
    let u = blade();
    let table = BladeTable::uniform(&u).unwrap();
    let b = Substructure::fe(&table, 0.0, ELEMENTS, u.length / ELEMENTS as f64, 0.0, 0.0, 0.0);
    let (f0, m0) = rotating_modes(&b, 0.0);
    let edge = (0..f0.len()).find(|&j| flap_share(&m0, j) < 1e-9).unwrap();
    let w0 = f0[edge];
    let omega = 0.1 * w0;
    let (f, m) = rotating_modes(&b, omega);
    let j = (0..f.len()).find(|&j| flap_share(&m, j) < 1e-9).unwrap();
    let k = (f[j] * f[j] - w0 * w0) / (omega * omega);
    eprintln!("edge: ω0 = {w0:.6} rad/s, ω = {:.6} rad/s, (ω² − ω0²)/Ω² = {k:.5} (K1 − 1 = 0.193)", f[j]);
    // 0.01 absolute, i.e. 1% of K1 as above.
    assert!((k - 0.193).abs() < 0.01 * 1.193, "edgewise coefficient {k} against 0.193");
}
