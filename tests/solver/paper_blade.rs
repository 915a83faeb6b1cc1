//! The default (Section 5) blade against the figures the paper states for it.
//!
//! References:
//! - total mass 10 t: Section 5 ("The length of the blade is 44.8 m with a total weight of 10 t");
//! - mass moment of inertia about x̄1 at the root, 3.185e6 kg m²: the calibration target of
//!   `resources/paper_blade.csv` (its header), chosen so that the Eq. 55 speed-up impulse
//!   29.12 · ½ · 3.5e4 · 10 N m s brings a rigid blade to the paper's 1.6 rad/s (5.096e6 / 1.6 = 3.185e6);
//! - fixed-base circular frequencies 5.15, 9.51, 14.23 rad/s with K = Ke + Kg(Ωn) + D([Ωn, 0, 0]),
//!   Ωn = 1.6 rad/s (Eq. 56): Section 5, quoting Holm-Jørgensen & Nielsen [11].
//! The table was calibrated to these on 20 elements of 2.24 m; 0.01% is the brief's tolerance and
//! the paper gives 3-4 digits, so a blade or assembly change that moves any figure in its 4th digit fails.

use faer::Mat;
use flexblade::beam::BladeTable;
use flexblade::modal;
use flexblade::profile::ProfileMatrix;
use flexblade::scene::{RootJoint, Scene, SceneConfig};
use flexblade::substructure::Substructure;
use nalgebra::Vector3;

const PAPER_OMEGA: [f64; 3] = [5.15, 9.51, 14.23];
const OMEGA_N: f64 = 1.6;
const TOL: f64 = 1e-4;

fn rel(a: f64, b: f64) -> f64 {
    (a - b) / b
}

/// The blade as `substructures` FE bodies of `elements` each, built outer to inner so that each
/// carries the centrifugal pull of the blade outboard of it (as the scene does).
fn bodies(substructures: usize, elements: usize) -> Vec<Substructure> {
    let t = BladeTable::paper();
    let ls = t.length() / substructures as f64;
    let le = ls / elements as f64;
    let mut out = Vec::new();
    let mut q = 0.0;
    for k in (0..substructures).rev() {
        out.push(Substructure::fe(&t, k as f64 * ls, elements, le, q, 0.0, 0.0));
        q = Substructure::q3_at_root(&t, k as f64 * ls, elements, le, q, 0.0);
    }
    out.reverse();
    out
}

/// D(ω) = Σ_pq (ω̃ω̃)_pq S_pq from the invariants (Eq. 10), as in tests/solver/reference.rs.
fn softening(b: &Substructure, w: Vector3<f64>) -> ProfileMatrix {
    let (d, s) = Substructure::centrifugal_softening_terms(&w);
    let mut out = b.mass.clone();
    out.set_lincomb(&[(d[0], &b.s_diag[0]), (d[1], &b.s_diag[1]), (d[2], &b.s_diag[2]), (s[0], &b.s_sym[0]), (s[1], &b.s_sym[1]), (s[2], &b.s_sym[2])]);
    out
}

#[test]
fn total_mass_is_ten_tonnes() {
    for (nb, ne) in [(1, 20), (2, 10)] {
        let m: f64 = bodies(nb, ne).iter().map(|b| b.mass_total).sum();
        eprintln!("{nb} x {ne} elements: Σ μ_e L_e = {m:.4} kg");
        assert!(rel(m, 10_000.0).abs() < TOL, "{nb} x {ne}: mass {m} kg against 10000 kg");
    }
    // The same from the mass matrix: a unit translation r along x1 has rᵀ M r = total mass.
    let b = &bodies(1, 20)[0];
    let mut r = vec![0.0; b.n];
    for k in 0..b.mesh.nodes() {
        r[6 * k] = 1.0;
    }
    let m = b.mass.quad(&r, &r);
    assert!(rel(m, b.mass_total).abs() < 1e-12, "rᵀ M r for a translation is {m}, mass_total {}", b.mass_total);
}

#[test]
fn moment_of_inertia_about_the_rotor_axis() {
    let b = &bodies(1, 20)[0];
    // A unit rigid rotation about x1 at the root: u2 = −x3, φ1 = −du2/dx3 = 1 at every node.
    let mut r = vec![0.0; b.n];
    for k in 0..b.mesh.nodes() {
        r[6 * k + 1] = -b.mesh.node_s3(k);
        r[6 * k + 3] = 1.0;
    }
    let j = b.mass.quad(&r, &r);
    eprintln!("rᵀ M r about x̄1 = {j:.6e} kg m² (∫ μ s3² = {:.6e})", b.second_moment);
    assert!(rel(j, 3.185e6).abs() < TOL, "rᵀ M r = {j} against 3.185e6 kg m²");
    // The cubic Hermite fields hold the linear u2 exactly, so the quadratic form equals ∫ μ s3².
    assert!(rel(j, b.second_moment).abs() < 1e-12, "rᵀ M r = {j} but ∫ μ s3² = {}", b.second_moment);
}

fn check(what: &str, freqs: &[f64]) {
    for (i, (&f, &p)) in freqs.iter().zip(PAPER_OMEGA.iter()).enumerate() {
        eprintln!("{what}: ω{} = {f:.5} rad/s (paper {p}, rel {:+.2e})", i + 1, rel(f, p));
        assert!(rel(f, p).abs() < TOL, "{what}: ω{} = {f} against {p} ({:e})", i + 1, rel(f, p));
    }
}

#[test]
fn fixed_base_frequencies_on_one_body() {
    let b = &bodies(1, 20)[0];
    let w = Vector3::new(OMEGA_N, 0.0, 0.0);
    let k: Mat<f64> = b.ke.to_dense() + b.kg_unit.to_dense() * faer::Scale(OMEGA_N * OMEGA_N) + softening(b, w).to_dense();
    let keep: Vec<usize> = (6..b.n).collect();
    let f = modal::frequencies(&modal::restrict(&k, &keep), &modal::restrict(&b.mass.to_dense(), &keep)).unwrap();
    check("1 body x 20", &f[..3]);
}

#[test]
fn fixed_base_frequencies_through_the_scene() {
    // Section 5's 2 x 10 elements with a clamped root: 6 root + 6 interface constraints.
    let cfg = SceneConfig { root_joint: RootJoint::Clamped, ..SceneConfig::full_fe() };
    let scene = Scene::new(&cfg).unwrap();
    assert_eq!(scene.system().model.n_constraints(), 12, "constraints of a clamped 2-substructure blade");
    assert_eq!(scene.n_dof(), 132, "FE DOF of 2 x 10 elements");
    let (f, _) = scene.fixed_base_modes(OMEGA_N).unwrap();
    // 132 − 12 = 120 constrained DOF, the same space as one clamped body of 20 elements.
    assert_eq!(f.len(), 120, "modes of the constrained model");
    check("scene 2 x 10, clamped", &f[..3]);

    // And it agrees with the single body to eigensolver precision (the same model in other coordinates):
    // this catches a Kg that ignores the outboard substructure's pull (−6% on ω1, per the table header).
    let b = &bodies(1, 20)[0];
    let w = Vector3::new(OMEGA_N, 0.0, 0.0);
    let k: Mat<f64> = b.ke.to_dense() + b.kg_unit.to_dense() * faer::Scale(OMEGA_N * OMEGA_N) + softening(b, w).to_dense();
    let keep: Vec<usize> = (6..b.n).collect();
    let g = modal::frequencies(&modal::restrict(&k, &keep), &modal::restrict(&b.mass.to_dense(), &keep)).unwrap();
    for i in 0..10 {
        assert!(rel(f[i], g[i]).abs() < 1e-8, "mode {}: scene {} against one body {}", i + 1, f[i], g[i]);
    }
}
