//! Fixed-free bases whose kept modes cannot move the outboard node B independently of the inboard
//! node A (`cms::joined_conditions`): with `skip_torsion_modes` no kept mode twists B (torsion and
//! bending are uncoupled in the element, so the bending modes' twist is round-off), and with fewer
//! than six suitable modes some motion of B is out of reach. The frame update's projection asked for
//! B's six values exactly anyway, a KKT system singular to round-off: P A = I failed by 0.89 (skip,
//! 9-42 modes) and 1.4e3 (3 modes), the Section 5 scene's Newton failed at 10.7-12.6 s with
//! 20 + 7, 30 + 7 and 42 + 7 modes and skip_torsion_modes, and the frame updates at 0.9-1.2 s
//! with 1-4 inner modes (every failed fixed-free run of the study).

use flexblade::beam::BladeTable;
use flexblade::cms::{self, Interface, ModeSelection, ReductionSpec};
use flexblade::scene::{Inputs, Reduction, Scene, SceneConfig};
use flexblade::substructure::Substructure;
use nalgebra::{DMatrix, DVector};

fn inner_fe() -> Substructure {
    // Substructure 1 of the paper blade with the pull of substructure 2 in its Kg (as tests/solver/cms.rs).
    let t = BladeTable::paper();
    let q = Substructure::q3_at_root(&t, 22.4, 10, 2.24, 0.0, 0.0);
    Substructure::fe(&t, 0.0, 10, 2.24, q, 0.0, 0.0)
}

fn fixed_free(fe: &Substructure, count: usize, skip_torsion: bool) -> cms::Basis {
    let spec = ReductionSpec { interface: Interface::FixedFree, modes: ModeSelection::Count(count), omega_n: 1.6, geometric_stiffness: true, skip_torsion };
    cms::basis(fe, &spec, false).unwrap()
}

fn dense(m: &faer::Mat<f64>) -> DMatrix<f64> {
    DMatrix::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)])
}

#[test]
fn projection_is_exact_in_the_span_when_node_b_is_not_free() {
    let fe = inner_fe();
    for (count, skip) in [(3, false), (5, false), (3, true), (9, true), (20, true), (42, true), (9, false)] {
        let b = fixed_free(&fe, count, skip);
        let pa = &b.projector * &b.a;
        let mut err = 0.0f64;
        for i in 0..pa.nrows() {
            for j in 0..pa.ncols() {
                err = err.max((pa[(i, j)] - if i == j { 1.0 } else { 0.0 }).abs());
            }
        }
        assert!(err < 1e-10, "{count} modes, skip_torsion {skip}: |P A − I| = {err:.3e}");
    }
}

/// The constrained M-orthogonal fit of `y` computed independently (nalgebra LU of the KKT system with
/// the conditions written out): min (y − A w)ᵀ M (y − A w) subject to w_b = y_A (node A is the six
/// boundary coordinates) and G (A w − y)_B = 0 for the given condition rows G on node B's six DOF.
fn explicit_fit(b: &cms::Basis, m: &DMatrix<f64>, y: &DVector<f64>, g: &DMatrix<f64>) -> DVector<f64> {
    let a = dense(&b.a);
    let (nf, nr) = (a.nrows(), a.ncols());
    let nb = nf - 6;
    let rows_b = a.rows(nb, 6).into_owned();
    let c = {
        let mut c = DMatrix::zeros(6 + g.nrows(), nr);
        for k in 0..6 {
            c[(k, k)] = 1.0;
        }
        c.rows_mut(6, g.nrows()).copy_from(&(g * &rows_b));
        c
    };
    let mut d = DVector::zeros(6 + g.nrows());
    d.rows_mut(0, 6).copy_from(&y.rows(0, 6));
    d.rows_mut(6, g.nrows()).copy_from(&(g * y.rows(nb, 6)));
    let nc = c.nrows();
    let mut kkt = DMatrix::zeros(nr + nc, nr + nc);
    kkt.view_mut((0, 0), (nr, nr)).copy_from(&(a.transpose() * m * &a));
    kkt.view_mut((0, nr), (nr, nc)).copy_from(&c.transpose());
    kkt.view_mut((nr, 0), (nc, nr)).copy_from(&c);
    let mut rhs = DVector::zeros(nr + nc);
    rhs.rows_mut(0, nr).copy_from(&(a.transpose() * m * y));
    rhs.rows_mut(nr, nc).copy_from(&d);
    let sol = kkt.lu().solve(&rhs).expect("the explicit fit's KKT system is regular");
    sol.rows(0, nr).into_owned()
}

#[test]
fn projection_outside_the_span_is_the_explicit_constrained_fit() {
    // A smooth, non-polynomial field (as tests/solver/cms.rs), not in span(A).
    let fe = inner_fe();
    let m = dense(&fe.mass.to_dense());
    let nf = fe.n;
    let y = DVector::from_fn(nf, |i, _| ((i as f64) * 0.37).sin() * 1e-2);
    let length = fe.length;
    // skip_torsion, 20 modes: every motion of B but its twist, which follows A's. The conditions on B
    // are then its five other DOF, exactly.
    let b = fixed_free(&fe, 20, true);
    let g = DMatrix::from_fn(5, 6, |i, j| if i == j { 1.0 } else { 0.0 });
    let want = explicit_fit(&b, &m, &y, &g);
    let got = dense(&b.projector) * &y;
    let dev = (&got - &want).amax() / want.amax();
    assert!(dev < 1e-9, "skip_torsion, 20 modes: P y against the explicit fit: {dev:.3e}");
    let ay = dense(&b.a) * &got;
    for i in 0..11 {
        let at = if i < 6 { i } else { nf - 12 + i };
        assert!((ay[at] - y[at]).abs() < 1e-12, "DOF {at} moved by {:.3e}", ay[at] - y[at]);
    }
    assert!((ay[nf - 1] - y[5]).abs() < 1e-12, "B's twist {:.6e} is not A's {:.6e}", ay[nf - 1], y[5]);
    // 3 modes, torsion kept: B reaches only what its three modes move, the conditions are
    // Φ_Bᵀ W² (A w − y)_B = 0 with W = diag(1/L, 1/L, 1/L, 1, 1, 1) (the documented weighting).
    let b = fixed_free(&fe, 3, false);
    let a = dense(&b.a);
    let w = DMatrix::from_diagonal(&DVector::from_fn(6, |i, _| if i < 3 { 1.0 / length } else { 1.0 }));
    let phi_b = a.view((nf - 6, 6), (6, 3)).into_owned();
    let g = phi_b.transpose() * &w * &w;
    let want = explicit_fit(&b, &m, &y, &g);
    let got = dense(&b.projector) * &y;
    let dev = (&got - &want).amax() / want.amax();
    assert!(dev < 1e-9, "3 modes: P y against the explicit fit: {dev:.3e}");
}

#[test]
fn the_directions_out_of_reach_are_named() {
    let fe = inner_fe();
    let n = fe.n;
    assert_eq!(fixed_free(&fe, 20, true).joined_deficient, vec![n - 1], "skip_torsion: B's twist");
    let mut three = fixed_free(&fe, 3, false).joined_deficient;
    three.sort();
    // Two flapwise modes and one edgewise: B's axial motion, its twist and one edgewise combination.
    assert_eq!(three.len(), 3);
    assert!(three.contains(&(n - 4)) && three.contains(&(n - 1)), "3 modes: {three:?}");
    assert!(fixed_free(&fe, 9, false).joined_deficient.is_empty());
    let spec = ReductionSpec { interface: Interface::FixedFixed, modes: ModeSelection::Count(3), omega_n: 1.6, geometric_stiffness: true, skip_torsion: true };
    assert!(cms::basis(&fe, &spec, false).unwrap().joined_deficient.is_empty(), "fixed-fixed: B is a boundary DOF");
}

/// Tip x̄1 and root F1 every 0.02 s over 10-30 s of the Section 5 scene, and the largest constraint
/// residual.
fn section5(cfg: &SceneConfig) -> (Vec<f64>, Vec<f64>, f64) {
    let mut s = Scene::new(cfg).unwrap();
    let (mut tip, mut f1, mut res) = (vec![], vec![], 0.0f64);
    for _ in 0..1500 {
        s.advance(0.02, &Inputs::default()).unwrap_or_else(|e| panic!("modes {} skip {}: {e}", cfg.modes, cfg.skip_torsion_modes));
        let o = s.outputs();
        res = res.max(o.constraint_residual);
        if s.time() >= 10.0 - 1e-9 {
            tip.push(o.tip[0]);
            f1.push(o.root_force[0]);
        }
    }
    (tip, f1, res)
}

/// RMS of (x − r) over RMS of r (the study's error measure).
fn rms_error(x: &[f64], r: &[f64]) -> f64 {
    let se: f64 = x.iter().zip(r).map(|(a, b)| (a - b).powi(2)).sum();
    let sr: f64 = r.iter().map(|b| b * b).sum();
    (se / sr).sqrt()
}

#[test]
fn section5_fixed_free_without_torsion_modes_runs_and_agrees() {
    let full = section5(&SceneConfig::full_fe());
    let ff = |modes: &str, skip: bool| section5(&SceneConfig { reduction: Reduction::FixedFree, modes: modes.into(), skip_torsion_modes: skip, ..SceneConfig::default() });
    // Every candidate (all 50 non-torsion modes per substructure): the full model with both
    // substructures rigid in torsion. Torsion is hardly excited here, so this is the full model
    // (measured 3.2e-4 in tip x̄1, 1.4e-4 in F1).
    let all = ff("all", true);
    let (et, ef) = (rms_error(&all.0, &full.0), rms_error(&all.1, &full.1));
    assert!(et < 1e-3 && ef < 1e-3, "skip_torsion, all candidates against the full model: tip {et:.3e}, F1 {ef:.3e}");
    // 20 + 7 without torsion modes (Newton failed at 12.19 s) spans what 30 + 9 with them does,
    // less the 10 + 2 torsion modes among those: the two runs differ by the torsion alone, which
    // the line above bounds (measured 3.1e-4 / 1.3e-4 apart, while each is 4.0e-2 / 1.1e-2 from
    // the full model).
    let skip = ff("20,7", true);
    let with = ff("30,9", false);
    let (dt, df) = (rms_error(&skip.0, &with.0), rms_error(&skip.1, &with.1));
    assert!(dt < 1e-3 && df < 1e-3, "20 + 7 skip against 30 + 9: tip {dt:.3e}, F1 {df:.3e}");
    // 2 + 3 with torsion (the frame updates failed at 1.10 s): runs, with its joints closed.
    let few = ff("2,3", false);
    for (name, r) in [("all, skip", all.2), ("20 + 7, skip", skip.2), ("2 + 3", few.2)] {
        assert!(r < 1e-6 * 44.8, "{name}: constraint residual {r:.3e} m");
    }
}

#[test]
fn the_scene_warns_of_a_substructure_rigid_in_torsion() {
    let messages = |modes: &str, skip: bool| Scene::new(&SceneConfig { reduction: Reduction::FixedFree, modes: modes.into(), skip_torsion_modes: skip, ..SceneConfig::default() }).unwrap().take_messages();
    let m = messages("20,7", true);
    assert!(m.iter().any(|l| l.starts_with("warning: substructure 1:") && l.contains("rigid in torsion")), "{m:#?}");
    // Torsion kept, 3 modes: B's reach is logged, without a warning about it; the warning there is
    // the speed watch's, that 3 + 7 fixed-free modes put the fixed-base frequencies 22 % off the full
    // FE model's (judged against it exactly since the interface error was found unseen, issue 18).
    let m = messages("3,7", false);
    assert!(m.iter().any(|l| l.starts_with("substructure 1:") && l.contains("in 3 direction(s)")), "{m:#?}");
    let warnings: Vec<&String> = m.iter().filter(|l| l.starts_with("warning")).collect();
    assert!(warnings.len() == 1 && warnings[0].contains("keep more modes"), "{m:#?}");
    // The paper's 9 + 12: B moves freely, nothing to report.
    assert!(!messages("", false).iter().any(|l| l.contains("cannot move")));
}
