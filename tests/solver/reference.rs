//! The default blade's FE matrices and rotating frequencies against an independent numpy/scipy
//! assembly (tests/reference/README.md): 20 elements of 2.24 m, one free body, 126 DOF.

use faer::Mat;
use flexblade::beam::BladeTable;
use flexblade::modal;
use flexblade::profile::ProfileMatrix;
use flexblade::substructure::Substructure;
use nalgebra::Vector3;

fn read_csv(name: &str) -> Vec<Vec<f64>> {
    let path = format!("{}/tests/reference/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{path}: {e}"))
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| l.split(',').map(|c| c.trim().parse::<f64>().unwrap()).collect())
        .collect()
}

fn blade() -> Substructure {
    Substructure::fe(&BladeTable::paper(), 0.0, 20, 2.24, 0.0, 0.0, 0.0)
}

/// D(ω) = Σ_pq (ω̃ω̃)_pq S_pq from the invariants (Eq. 10).
fn softening(b: &Substructure, w: Vector3<f64>) -> ProfileMatrix {
    let (d, s) = Substructure::centrifugal_softening_terms(&w);
    let mut out = b.mass.clone();
    out.set_lincomb(&[(d[0], &b.s_diag[0]), (d[1], &b.s_diag[1]), (d[2], &b.s_diag[2]), (s[0], &b.s_sym[0]), (s[1], &b.s_sym[1]), (s[2], &b.s_sym[2])]);
    out
}

fn assert_matches(name: &str, ours: &Mat<f64>, reference: &[Vec<f64>]) {
    let n = ours.nrows();
    assert_eq!(reference.len(), n, "{name}: size");
    let scale = reference.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut worst = 0.0f64;
    for i in 0..n {
        for j in 0..n {
            worst = worst.max((ours[(i, j)] - reference[i][j]).abs() / scale);
        }
    }
    // Tolerance 1e-9 of the largest entry: the reference is written with 17 digits.
    assert!(worst < 1e-9, "{name}: worst entry differs by {worst:e} of the largest entry");
}

#[test]
fn elastic_stiffness_matches_reference() {
    assert_matches("Ke", &blade().ke.to_dense(), &read_csv("Ke.csv"));
}

#[test]
fn mass_matches_reference() {
    assert_matches("M", &blade().mass.to_dense(), &read_csv("M.csv"));
}

#[test]
fn geometric_stiffness_matches_reference() {
    let kg = blade().kg_unit.to_dense() * faer::Scale(1.6f64 * 1.6);
    assert_matches("Kg(1.6)", &kg, &read_csv("Kg.csv"));
}

#[test]
fn centrifugal_softening_matches_reference() {
    let b = blade();
    assert_matches("D(1.6)", &softening(&b, Vector3::new(1.6, 0.0, 0.0)).to_dense(), &read_csv("D.csv"));
}

#[test]
fn rotating_frequencies_match_reference() {
    let b = blade();
    let w = 1.6;
    let k = b.ke.to_dense() + b.kg_unit.to_dense() * faer::Scale(w * w) + softening(&b, Vector3::new(w, 0.0, 0.0)).to_dense();
    let keep: Vec<usize> = (6..b.n).collect();
    let f = modal::frequencies(&modal::restrict(&k, &keep), &modal::restrict(&b.mass.to_dense(), &keep)).unwrap();
    let reference: Vec<f64> = read_csv("omega_rot.csv").into_iter().flatten().collect();
    for (i, r) in reference.iter().enumerate() {
        let rel = (f[i] - r).abs() / r;
        // 1e-8 relative: both are double-precision eigenvalues of the same matrices.
        assert!(rel < 1e-8, "mode {}: {} against {} ({rel:e})", i + 1, f[i], r);
    }
}
