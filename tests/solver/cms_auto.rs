//! modes = "auto" (issue 5, section 5): the chosen reduced models meet their tolerance against the full
//! FE model with the same mesh, Δt and α on the Section 5 scene, the estimate behind the choice
//! agrees with an independent static solve, and the parameter checks.

use faer::Mat;
use faer::linalg::solvers::Solve;
use flexblade::beam::BladeTable;
use flexblade::cms::{self, Interface, ModeSelection, ReductionSpec};
use flexblade::scene::{Inputs, Reduction, Scene, SceneConfig};
use flexblade::substructure::Substructure;

/// Tip x̄1 and root F1 over 10-30 s of the 30 s Section 5 scene, every 0.02 s step.
fn run(cfg: &SceneConfig) -> (Vec<f64>, Vec<f64>, usize, Vec<usize>) {
    let mut s = Scene::new(cfg).unwrap();
    let kept = s.system().model.bodies.iter().map(|b| b.basis.as_ref().map_or(usize::MAX, |b| b.kept.len())).collect();
    let (mut tip, mut f1) = (vec![], vec![]);
    for _ in 0..1500 {
        s.advance(0.02, &Inputs::default()).unwrap();
        if s.time() >= 10.0 - 1e-9 {
            let o = s.outputs();
            tip.push(o.tip[0]);
            f1.push(o.root_force[0]);
        }
    }
    (tip, f1, s.n_dof(), kept)
}

/// RMS of (x − x_ref) over RMS of x_ref (the study's error measure).
fn rms_error(x: &[f64], r: &[f64]) -> f64 {
    let se: f64 = x.iter().zip(r).map(|(a, b)| (a - b).powi(2)).sum();
    let sr: f64 = r.iter().map(|b| b * b).sum();
    (se / sr).sqrt()
}

/// The auto models for tolerance 1e-1 to 1e-4 with `reduction` against the full FE model: RMS errors
/// of tip x̄1 and root F1 within the tolerance, fewer DOF than the full model, counts that never fall
/// as the tolerance does. Returns the counts.
fn auto_models_meet(reduction: Reduction) -> Vec<Vec<usize>> {
    let full = run(&SceneConfig::full_fe());
    let mut prev: Option<Vec<usize>> = None;
    let mut out = vec![];
    for tol in [1e-1, 1e-2, 1e-3, 1e-4] {
        let cfg = SceneConfig { reduction, modes: "auto".into(), tolerance: tol, ..SceneConfig::default() };
        let (tip, f1, n_dof, kept) = run(&cfg);
        let (et, ef) = (rms_error(&tip, &full.0), rms_error(&f1, &full.1));
        eprintln!("{reduction:?}, tolerance {tol:e}: modes {kept:?}, {n_dof} DOF, errors tip x1 {et:.2e}, F1 {ef:.2e}");
        assert!(et <= tol && ef <= tol, "{reduction:?}, tolerance {tol:e}: errors tip {et:.3e}, F1 {ef:.3e} with modes {kept:?}");
        // Fewer DOF than the full model (132), and no fewer modes as the tolerance falls.
        assert!(n_dof < full.2, "tolerance {tol:e}: {n_dof} DOF, the full model has {}", full.2);
        if let Some(p) = &prev {
            assert!(kept.iter().zip(p).all(|(k, q)| k >= q), "tolerance {tol:e}: modes {kept:?} after {p:?}");
        }
        prev = Some(kept.clone());
        out.push(kept);
    }
    out
}

#[test]
fn auto_models_meet_their_tolerance_against_the_full_model() {
    auto_models_meet(Reduction::FixedFixed);
}

#[test]
fn fixed_free_auto_models_meet_their_tolerance_against_the_full_model() {
    // Issue 5: the inner fixed-free substructure is loaded at its free outboard node by the outer
    // one. Without the interface patterns auto kept 10 + 9 modes at 1e-3, 8.8e-2 in tip x̄1.
    let counts = auto_models_meet(Reduction::FixedFree);
    // The outermost substructure has the same basis either way (joined at its inboard node only), so
    // "ff,fr" chooses what the fixed-fixed pair does, and the inner fixed-free one is what changed.
    for (tol, ff) in [1e-1, 1e-2, 1e-3, 1e-4].into_iter().zip(counts) {
        let kept = |cfg: SceneConfig| -> Vec<usize> { Scene::new(&cfg).unwrap().system().model.bodies.iter().map(|b| b.basis.as_ref().unwrap().kept.len()).collect() };
        let base = SceneConfig { modes: "auto".into(), tolerance: tol, ..SceneConfig::default() };
        let fixed_fixed = kept(SceneConfig { reduction: Reduction::FixedFixed, ..base.clone() });
        let mixed = kept(SceneConfig { reduction_per_substructure: "ff,fr".into(), ..base.clone() });
        assert_eq!(mixed, fixed_fixed, "tolerance {tol:e}: ff,fr against the fixed-fixed pair");
        assert_eq!(ff[1], fixed_fixed[1], "tolerance {tol:e}: the outermost substructure's count");
    }
}

#[test]
fn estimate_agrees_with_an_independent_static_solve() {
    // r_k(f) = fᵀ(K⁻¹ f − Σ_{j≤k} φ_j φ_jᵀ f / ω_j²) / fᵀ K⁻¹ f, with K⁻¹ f from an LU solve of the
    // Eq. 56 interior stiffness (not from the modes), times the amplification of the next mode.
    let t = BladeTable::paper();
    let fe = Substructure::fe(&t, 22.4, 10, 2.24, 0.0, 0.0, 0.0);
    let spec = ReductionSpec { interface: Interface::FixedFixed, modes: ModeSelection::All, omega_n: 1.6, geometric_stiffness: true, skip_torsion: false };
    let modes = cms::interior_modes(&fe, &spec, true).unwrap();
    let k = cms::mode_stiffness(&fe, 1.6, true);
    let ie = &modes.interior;
    let kee = Mat::from_fn(ie.len(), ie.len(), |i, j| k[(ie[i], ie[j])]);
    let lu = kee.partial_piv_lu();
    let wl = 3.0;
    for (name, f) in cms::load_patterns(&fe, Some(6.72)) {
        let fe_ = Mat::from_fn(ie.len(), 1, |i, _| f[ie[i]]);
        let x = lu.solve(&fe_);
        let compliance: f64 = (0..ie.len()).map(|i| fe_[(i, 0)] * x[(i, 0)]).sum();
        let est = cms::truncation_estimates(&modes, &f, wl);
        assert_eq!(est.len(), ie.len() + 1);
        for kk in [0, 1, 3, 12, 30, 59] {
            let mut kept = 0.0;
            for j in 0..kk {
                let c: f64 = (0..ie.len()).map(|r| modes.phi[(r, j)] * fe_[(r, 0)]).sum();
                kept += c * c / modes.lambda[j];
            }
            let amp = 1.0 / (1.0 - (wl / modes.freqs[kk]).powi(2)).abs();
            let want = (compliance - kept) / compliance * amp;
            // The eigenvectors' accuracy limits the agreement of the difference, not the sum.
            assert!((est[kk] - want).abs() <= 1e-6 * want.abs() + 1e-10, "{name}, k = {kk}: {} against {want}", est[kk]);
        }
        assert_eq!(est[ie.len()], 0.0, "{name}: nothing is left out with every mode");
        // Left-out energy and amplification both fall as modes are added (every mode is above ω_L).
        assert!(est.windows(2).all(|w| w[1] <= w[0] + 1e-10), "{name}: the estimate rises with a mode added");
    }
}

#[test]
fn auto_parameter_checks() {
    let auto = SceneConfig { reduction: Reduction::FixedFixed, modes: "auto".into(), ..SceneConfig::default() };
    for bad in [0.0, 1.0, -1e-3, f64::NAN, f64::INFINITY] {
        let e = Scene::new(&SceneConfig { tolerance: bad, ..auto.clone() }).unwrap_err().to_string();
        assert!(e.contains("tolerance"), "{bad}: {e}");
    }
    let e = Scene::new(&SceneConfig { mode_cutoff: 100.0, ..auto.clone() }).unwrap_err().to_string();
    assert!(e.contains("mode_cutoff"), "{e}");
    // Unused, and harmless, with the full FE model.
    let full = Scene::new(&SceneConfig { reduction: Reduction::Full, ..auto.clone() }).unwrap();
    assert_eq!(full.n_dof(), 132);
    // "AUTO" reads as "auto".
    let a = Scene::new(&auto).unwrap().n_dof();
    let b = Scene::new(&SceneConfig { modes: " AUTO ".into(), ..auto }).unwrap().n_dof();
    assert_eq!(a, b);
}

#[test]
fn modes_below_the_cutoff_are_always_kept() {
    // A speed-up pulse of t1 = 0.1 s puts the load band at 2π/t1 = 62.8 rad/s: with a loose tolerance
    // every fixed-interface mode below 3 x 62.8 rad/s must still be kept (frequencies from an
    // independent build of the two substructures), and more modes than with the default band (1.6 rad/s).
    let t = BladeTable::paper();
    let q = Substructure::q3_at_root(&t, 22.4, 10, 2.24, 0.0, 0.0);
    let subs = [(Substructure::fe(&t, 0.0, 10, 2.24, q, 0.0, 0.0), false), (Substructure::fe(&t, 22.4, 10, 2.24, 0.0, 0.0, 0.0), true)];
    let loose = SceneConfig { reduction: Reduction::FixedFixed, modes: "auto".into(), tolerance: 0.9, ..SceneConfig::default() };
    let mut fast = loose.clone();
    fast.load.t1 = 0.1;
    fast.load.t2 = 1.0;
    let band = 2.0 * std::f64::consts::PI / 0.1;
    assert!((fast.load_band() - band).abs() < 1e-12 && (loose.load_band() - 1.6).abs() < 1e-12);
    let kept = |cfg: &SceneConfig| -> Vec<usize> { Scene::new(cfg).unwrap().system().model.bodies.iter().map(|b| b.basis.as_ref().unwrap().kept.len()).collect() };
    let (k_fast, k_loose) = (kept(&fast), kept(&loose));
    for (i, (fe, outermost)) in subs.iter().enumerate() {
        let spec = ReductionSpec { interface: Interface::FixedFixed, modes: ModeSelection::All, omega_n: 1.6, geometric_stiffness: true, skip_torsion: false };
        let below = cms::interior_modes(fe, &spec, *outermost).unwrap().freqs.iter().filter(|w| **w < cms::AUTO_CUTOFF * band).count();
        assert!(below >= 3, "substructure {}: only {below} modes below the cutoff", i + 1);
        assert!(k_fast[i] >= below, "substructure {}: {} kept, {below} below the cutoff", i + 1, k_fast[i]);
        assert!(k_fast[i] > k_loose[i], "substructure {}: {} kept at 62.8 rad/s, {} at 1.6 rad/s", i + 1, k_fast[i], k_loose[i]);
    }
}

#[test]
fn tip_share_agrees_with_a_static_solve_of_the_whole_clamped_blade() {
    // The weighting of the outermost substructure's tip estimate (cms::auto_count): its own static tip
    // response hₑᵀ Kₑₑ⁻¹ fₑ and what truncation leaves of it (cms::output_residuals), over the whole
    // blade's static tip x̄1 Gᵀ f (cms::tip_influence, the two substructures assembled). Independently:
    // the whole blade built as ONE FE body of 20 elements (its own Kg integration), clamped at the
    // root and LU-solved for each load pattern placed on its outer half; the outer substructure's
    // Kₑₑ LU-solved for its own tip response. Agreement to 1e-9 (rounding of two dense solves).
    let t = BladeTable::paper();
    let q = Substructure::q3_at_root(&t, 22.4, 10, 2.24, 0.0, 0.0);
    let bodies = [Substructure::fe(&t, 0.0, 10, 2.24, q, 0.0, 0.0), Substructure::fe(&t, 22.4, 10, 2.24, 0.0, 0.0, 0.0)];
    let g = cms::tip_influence(&bodies, 1.6, true).unwrap();
    let whole = Substructure::fe(&t, 0.0, 20, 2.24, 0.0, 0.0, 0.0);
    let kw = cms::mode_stiffness(&whole, 1.6, true);
    let nw = whole.n;
    let lu_w = Mat::from_fn(nw - 6, nw - 6, |i, j| kw[(i + 6, j + 6)]).partial_piv_lu();
    let blade_tip = |f: &[f64], off: usize| -> f64 {
        let fv = Mat::from_fn(nw - 6, 1, |i, _| f.get((i + 6).wrapping_sub(off)).copied().unwrap_or(0.0));
        lu_w.solve(&fv)[(nw - 12, 0)]
    };
    // Inner patterns too: the influence must hold on every substructure.
    for (name, f) in cms::load_patterns(&bodies[0], None) {
        let (a, b) = (g[0].iter().zip(&f).map(|(x, y)| x * y).sum::<f64>(), blade_tip(&f, 0));
        assert!((a - b).abs() <= 1e-9 * b.abs(), "inner {name}: Gᵀf {a} against {b}");
    }
    let outer = &bodies[1];
    let spec = ReductionSpec { interface: Interface::FixedFixed, modes: ModeSelection::All, omega_n: 1.6, geometric_stiffness: true, skip_torsion: false };
    let modes = cms::interior_modes(outer, &spec, true).unwrap();
    let ie = &modes.interior;
    let ks = cms::mode_stiffness(outer, 1.6, true);
    let lu_s = Mat::from_fn(ie.len(), ie.len(), |i, j| ks[(ie[i], ie[j])]).partial_piv_lu();
    let tip_row = ie.iter().position(|&i| i == outer.n - 6).unwrap();
    let mut h = vec![0.0; outer.n];
    h[outer.n - 6] = 1.0;
    let wl = 1.6;
    let mut shares = vec![];
    for (name, f) in cms::load_patterns(outer, Some(6.72)) {
        let blade = blade_tip(&f, 60);
        let gf: f64 = g[1].iter().zip(&f).map(|(x, y)| x * y).sum();
        assert!((gf - blade).abs() <= 1e-9 * blade.abs(), "{name}: Gᵀf {gf} against the one-body solve {blade}");
        let own = lu_s.solve(&Mat::from_fn(ie.len(), 1, |i, _| f[ie[i]]))[(tip_row, 0)];
        let (d, own_modal) = cms::output_residuals(&modes, &f, &h, wl);
        assert!((own_modal - own).abs() <= 1e-9 * own.abs(), "{name}: modal {own_modal} against the LU {own}");
        // d_k = amp_k · max_{k' ≥ k} |own − Σ_{j < k'} (hᵀφ_j)(φ_jᵀf)/ω_j²|, the residual from the LU total.
        let mut resid = vec![0.0; ie.len() + 1];
        let mut head = 0.0;
        for k in 0..=ie.len() {
            resid[k] = (own - head).abs();
            if k < ie.len() {
                let a: f64 = (0..ie.len()).map(|r| modes.phi[(r, k)] * h[ie[r]]).sum();
                let c: f64 = (0..ie.len()).map(|r| modes.phi[(r, k)] * f[ie[r]]).sum();
                head += a * c / modes.lambda[k];
            }
        }
        for k in [0, 1, 3, 9, 12, 24, 29, 45] {
            let amp = 1.0 / (1.0 - (wl / modes.freqs[k]).powi(2)).abs();
            let want = resid[k..].iter().cloned().fold(0.0, f64::max) * amp;
            assert!((d[k] - want).abs() <= 1e-9 * own.abs(), "{name}, k = {k}: {} against {want}", d[k]);
        }
        assert!(d.windows(2).all(|w| w[1] <= w[0]), "{name}: the tip residual bound rises with a mode added");
        let share = own.abs() / blade.abs();
        assert!(share > 0.0 && share < 1.0, "{name}: share {share}");
        shares.push((name, share, d, blade));
    }
    // The report of the choice carries the worst pattern's share and estimate d_k / |Gᵀ f|.
    let a = cms::AutoSpec { target: 5e-4, omega_load: wl, load_s3: Some(6.72), joined_both_ends: false, tip_lever: None };
    let spec_auto = ReductionSpec { modes: ModeSelection::Auto(a), ..spec };
    let b = cms::basis_in_blade(outer, &spec_auto, true, Some(&g[1])).unwrap();
    let r = b.auto.unwrap();
    let k = b.kept.len();
    assert_eq!(r.output, "tip x1");
    let (_, share, d, blade) = shares.iter().find(|s| s.0 == r.worst).unwrap();
    assert!((r.share.unwrap() - share).abs() <= 1e-9 * share, "share {:?} against {share}", r.share);
    assert!((r.estimate - d[k] / blade.abs()).abs() <= 1e-9 * r.estimate, "estimate {} against {}", r.estimate, d[k] / blade.abs());
    assert!(r.estimate <= 5e-4 && r.estimate_one_fewer.unwrap() > 5e-4);
}

#[test]
fn inner_fixed_free_tip_estimate_agrees_with_static_solves() {
    // The inner substructure of a fixed-free pair (cms::auto_count with tip_lever = L = 22.4 m): its
    // tip x̄1 output is hₑ = e_u1(B) + L e_φ2(B), what node B's motion carries out to the tip, and its
    // loads include a unit force x1 and moment x2 at B (cms::interface_patterns).
    let t = BladeTable::paper();
    let q = Substructure::q3_at_root(&t, 22.4, 10, 2.24, 0.0, 0.0);
    let bodies = [Substructure::fe(&t, 0.0, 10, 2.24, q, 0.0, 0.0), Substructure::fe(&t, 22.4, 10, 2.24, 0.0, 0.0, 0.0)];
    let inner = &bodies[0];
    let n = inner.n;
    let mut h = vec![0.0; n];
    h[n - 6] = 1.0;
    h[n - 2] = 22.4;
    let mut patterns = cms::load_patterns(inner, None);
    patterns.extend(cms::interface_patterns(inner));
    assert_eq!(patterns.len(), 4);
    let solve_own = |k: &Mat<f64>, f: &[f64]| -> f64 {
        // Clamped at node A: interior = DOF 6.. (fixed-free).
        let lu = Mat::from_fn(n - 6, n - 6, |i, j| k[(i + 6, j + 6)]).partial_piv_lu();
        let x = lu.solve(&Mat::from_fn(n - 6, 1, |i, _| f[i + 6]));
        (0..n - 6).map(|i| h[i + 6] * x[(i, 0)]).sum()
    };
    // The transfer: at rest without geometric stiffness the outer substructure carries no stress
    // under a load on the inner one and moves rigidly with node B, so the whole clamped blade's tip
    // x̄1 (cms::tip_influence, both substructures assembled) is exactly hₑᵀ Kₑₑ⁻¹ fₑ of the inner one.
    let g0 = cms::tip_influence(&bodies, 0.0, false).unwrap();
    let ke = cms::mode_stiffness(inner, 0.0, false);
    for (name, f) in &patterns {
        let (blade, own) = (g0[0].iter().zip(f).map(|(a, b)| a * b).sum::<f64>(), solve_own(&ke, f));
        assert!((blade - own).abs() <= 1e-9 * own.abs(), "{name}: blade tip {blade} against B carried out {own}");
    }
    // At 1.6 rad/s with Kg: the modal tip response and residuals against the LU solve of Kₑₑ.
    let spec = ReductionSpec { interface: Interface::FixedFree, modes: ModeSelection::All, omega_n: 1.6, geometric_stiffness: true, skip_torsion: false };
    let modes = cms::interior_modes(inner, &spec, false).unwrap();
    assert_eq!(modes.interior, (6..n).collect::<Vec<_>>());
    let k = cms::mode_stiffness(inner, 1.6, true);
    let g = cms::tip_influence(&bodies, 1.6, true).unwrap();
    let wl = 1.6;
    let ne = n - 6;
    let mut rel = vec![];
    for (name, f) in &patterns {
        let own = solve_own(&k, f);
        let (d, own_modal) = cms::output_residuals(&modes, f, &h, wl);
        assert!((own_modal - own).abs() <= 1e-9 * own.abs(), "{name}: modal {own_modal} against the LU {own}");
        let mut resid = vec![0.0; ne + 1];
        let mut head = 0.0;
        for kk in 0..=ne {
            resid[kk] = (own - head).abs();
            if kk < ne {
                let a: f64 = (0..ne).map(|r| modes.phi[(r, kk)] * h[r + 6]).sum();
                let c: f64 = (0..ne).map(|r| modes.phi[(r, kk)] * f[r + 6]).sum();
                head += a * c / modes.lambda[kk];
            }
        }
        for kk in [0, 1, 10, 30, 49, 50, 52, 59] {
            let amp = 1.0 / (1.0 - (wl / modes.freqs[kk]).powi(2)).abs();
            let want = resid[kk..].iter().cloned().fold(0.0, f64::max) * amp;
            assert!((d[kk] - want).abs() <= 1e-9 * own.abs(), "{name}, k = {kk}: {} against {want}", d[kk]);
        }
        let blade: f64 = g[0].iter().zip(f).map(|(a, b)| a * b).sum();
        rel.push((*name, d.iter().map(|v| v / blade.abs()).collect::<Vec<_>>()));
    }
    // The choice: the fewest modes whose largest relative tip (or root-F1) estimate meets the target.
    let target = 5e-4;
    let a = cms::AutoSpec { target, omega_load: wl, load_s3: None, joined_both_ends: false, tip_lever: Some(22.4) };
    let b = cms::basis_in_blade(inner, &ReductionSpec { modes: ModeSelection::Auto(a), ..spec }, false, Some(&g[0])).unwrap();
    let r = b.auto.unwrap();
    let kk = b.kept.len();
    assert_eq!(r.output, "tip x1");
    let worst = rel.iter().map(|(_, e)| e[kk]).fold(0.0, f64::max);
    assert!((r.estimate - worst).abs() <= 1e-9 * worst, "estimate {} against {worst}", r.estimate);
    assert!(rel.iter().all(|(_, e)| e[kk] <= target), "k = {kk}");
    assert!(rel.iter().any(|(_, e)| e[kk - 1] > target), "k = {kk}: one mode fewer would do");
    // Without the interface patterns (the earlier choice, 10 modes here) the moment at B is missed:
    // its relative tip error with those modes is far above the target.
    let moment = &rel.iter().find(|(n, _)| *n == "interface moment x2").unwrap().1;
    assert!(moment[10] > 100.0 * target, "moment at B with 10 modes: {:e}", moment[10]);
}

#[test]
fn auto_reports_a_target_it_cannot_meet() {
    // When candidates are left out (skip_torsion_modes), every candidate may not reach the target:
    // the choice is then all candidates, with the estimate above the target (the scene logs a
    // warning). Here the mode that carries the interface moment's tip response (the largest drop,
    // measured in inner_fixed_free_tip_estimate_agrees_with_static_solves) is taken out by hand.
    let t = BladeTable::paper();
    let q = Substructure::q3_at_root(&t, 22.4, 10, 2.24, 0.0, 0.0);
    let inner = Substructure::fe(&t, 0.0, 10, 2.24, q, 0.0, 0.0);
    let spec = ReductionSpec { interface: Interface::FixedFree, modes: ModeSelection::All, omega_n: 1.6, geometric_stiffness: true, skip_torsion: false };
    let mut modes = cms::interior_modes(&inner, &spec, false).unwrap();
    let mut h = vec![0.0; inner.n];
    h[inner.n - 6] = 1.0;
    h[inner.n - 2] = 22.4;
    let f = &cms::interface_patterns(&inner)[1].1;
    let (d, _) = cms::output_residuals(&modes, f, &h, 1.6);
    let drop = (0..modes.candidates.len()).max_by(|&a, &b| (d[a] - d[a + 1]).total_cmp(&(d[b] - d[b + 1]))).unwrap();
    modes.candidates.retain(|&j| j != drop);
    let a = cms::AutoSpec { target: 1e-4, omega_load: 1.6, load_s3: None, joined_both_ends: false, tip_lever: Some(22.4) };
    let (k, r) = cms::auto_count(&inner, &modes, &a, false, None);
    assert_eq!(k, modes.candidates.len());
    assert!(r.estimate > 1e-4, "estimate {:e} with mode {drop} left out", r.estimate);
}
