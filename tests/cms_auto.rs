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

#[test]
fn auto_models_meet_their_tolerance_against_the_full_model() {
    let full = run(&SceneConfig::full_fe());
    let mut prev: Option<Vec<usize>> = None;
    for tol in [1e-1, 1e-2, 1e-3, 1e-4] {
        let cfg = SceneConfig { reduction: Reduction::FixedFixed, modes: "auto".into(), tolerance: tol, ..SceneConfig::default() };
        let (tip, f1, n_dof, kept) = run(&cfg);
        let (et, ef) = (rms_error(&tip, &full.0), rms_error(&f1, &full.1));
        eprintln!("tolerance {tol:e}: modes {kept:?}, {n_dof} DOF, errors tip x1 {et:.2e}, F1 {ef:.2e}");
        assert!(et <= tol && ef <= tol, "tolerance {tol:e}: errors tip {et:.3e}, F1 {ef:.3e} with modes {kept:?}");
        // Fewer modes than the complete basis (132 DOF), and no fewer as the tolerance falls.
        assert!(n_dof < full.2, "tolerance {tol:e}: {n_dof} DOF, the full model has {}", full.2);
        if let Some(p) = &prev {
            assert!(kept.iter().zip(p).all(|(k, q)| k >= q), "tolerance {tol:e}: modes {kept:?} after {p:?}");
        }
        prev = Some(kept);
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
