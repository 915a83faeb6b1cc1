//! Issue 18: which default reduced model for blades other than the paper's? Measured on the NREL 5-MW
//! blade (BeamDyn files, `blade_file = "nrel5mw"`) on its 1.5 m hub at rated speed, 1.267 rad/s, driven
//! (root joint 3), no scene load, no gravity, 2 x 10 elements (the defaults), Δt = 0.02 s, α = 0.08: the
//! fixed-base frequencies at 1.267 rad/s and a flapwise tip pulse (8 kN for 0.2 s from t = 2 s, 0.49 m
//! peak tip deflection) of each reduced model against the full FE model of the same mesh
//! (docs/reduced-models.md, "Blades other than the paper's").

use std::path::Path;

use flexblade::scene::{BladeSource, Inputs, Reduction, RootJoint, Scene, SceneConfig};

const OMEGA: f64 = 1.267;
const LENGTH: f64 = 61.5;

fn blade() -> BladeSource {
    BladeSource::File(Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/nrel5mw/NRELOffshrBsline5MW_BeamDyn.dat"))
}

fn base(nb: usize, ne: usize, reduction: Reduction, modes: &str, tolerance: f64) -> SceneConfig {
    SceneConfig {
        blade: blade(),
        root_joint: RootJoint::PrescribedSpeed,
        substructures: nb,
        elements: ne,
        hub_radius: 1.5,
        scene_load: false,
        load_radius: LENGTH,
        rotor_speed0: OMEGA,
        reduction,
        modes: modes.into(),
        tolerance,
        ..SceneConfig::default()
    }
}

struct Run {
    dof: usize,
    kept: Vec<usize>,
    /// tip_flap, tip_edge, root_m_flap, |root_force|, |root_moment| and the vectors.
    tip_flap: Vec<f64>,
    tip_edge: Vec<f64>,
    m_flap: Vec<f64>,
    force: Vec<[f64; 3]>,
    moment: Vec<[f64; 3]>,
    newton: usize,
}

fn pulse_inputs(t: f64, f: f64, t0: f64, width: f64) -> Inputs {
    let on = t > t0 + 1e-9 && t <= t0 + width + 1e-9;
    Inputs { f_ext: [if on { f } else { 0.0 }, 0.0, 0.0], rotor_speed_in: OMEGA, ..Inputs::default() }
}

fn run(cfg: &SceneConfig, f: f64, width: f64, t_end: f64, h: f64) -> Run {
    let mut s = Scene::new(cfg).unwrap();
    s.take_messages();
    let kept = s.system().model.bodies.iter().map(|b| b.basis.as_ref().map_or(usize::MAX, |b| b.kept.len())).collect();
    let steps = (t_end / h).round() as usize;
    let mut r = Run { dof: s.n_dof(), kept, tip_flap: vec![], tip_edge: vec![], m_flap: vec![], force: vec![], moment: vec![], newton: 0 };
    for k in 1..=steps {
        let t = k as f64 * h;
        s.advance(h, &pulse_inputs(t, f, 2.0, width)).unwrap();
        let o = s.loads_and_motion();
        r.newton += o.newton_iterations;
        r.tip_flap.push(o.tip_flap);
        r.tip_edge.push(o.tip_edge);
        r.m_flap.push(o.root_m_flap);
        r.force.push(o.root_force);
        r.moment.push(o.root_moment);
    }
    r
}

fn dev1(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().map(|x| x.abs()).fold(0.0, f64::max);
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / scale
}
fn norm(v: &[f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}
fn dev3(a: &[[f64; 3]], b: &[[f64; 3]]) -> f64 {
    let scale = b.iter().map(norm).fold(0.0, f64::max);
    a.iter().zip(b).map(|(x, y)| norm(&[x[0] - y[0], x[1] - y[1], x[2] - y[2]])).fold(0.0, f64::max) / scale
}
fn freqs(cfg: &SceneConfig) -> Vec<f64> {
    let c = SceneConfig { root_joint: RootJoint::Clamped, rotor_speed0: 0.0, modes_omega: Some(OMEGA), ..cfg.clone() };
    Scene::new(&c).unwrap().fixed_base_modes(OMEGA).unwrap().0
}

/// The pulse window's deviations (t ≥ 2 s, before the pulse the runs differ only by the start
/// transient of the blade spun up undeflected): tip_flap, tip_edge, root_m_flap, root force, root moment.
fn pulse_errors(r: &Run, full: &Run) -> [f64; 5] {
    let k0 = 99;
    [
        dev1(&r.tip_flap[k0..], &full.tip_flap[k0..]),
        dev1(&r.tip_edge[k0..], &full.tip_edge[k0..]),
        dev1(&r.m_flap[k0..], &full.m_flap[k0..]),
        dev3(&r.force[k0..], &full.force[k0..]),
        dev3(&r.moment[k0..], &full.moment[k0..]),
    ]
}

/// The measurement behind the NREL 5-MW decision, as a regression guard (measured 2x10, 8 kN x 0.2 s):
/// - the paper's counts (3 + 12, 33 DOF): first 8 frequencies within 9.3e-4, tip flap 2.7e-3, root
///   force 5.2e-3, but root flap moment 1.46e-2 and root moment 1.48e-2: they miss 1 % in the root
///   moment only;
/// - 4 + 12 (34 DOF, one inner mode more): frequencies within 9.3e-4, every output within 5.3e-3;
/// - `modes = "auto"` at 1e-2 (0 + 8, 26 DOF) and 1e-3 (0 + 23, 41 DOF): 7th/8th frequency 6-7 % off,
///   tip flap 2.4e-2 / 2.1e-2, root flap moment 1.34e-1 / 1.20e-1: far off 1 %.
#[test]
fn nrel5mw_reduced_models_against_full() {
    let (f, width) = (8000.0, 0.2);
    let full_cfg = base(2, 10, Reduction::Full, "", 1e-2);
    let ff = freqs(&full_cfg);
    let full = run(&full_cfg, f, width, 20.0, 0.02);
    let peak = full.tip_flap.iter().map(|x| x.abs()).fold(0.0, f64::max);
    assert!((0.4..0.6).contains(&peak), "peak tip flap {peak} m");
    assert_eq!(full.dof, 132);
    eprintln!("full: 132 DOF, {:.2} Newton iterations/step", full.newton as f64 / full.tip_flap.len() as f64);
    let case = |modes: &str, tol: f64| {
        let cfg = base(2, 10, Reduction::FixedFixed, modes, tol);
        let fr = freqs(&cfg);
        let ferr: Vec<f64> = fr.iter().zip(&ff).take(8).map(|(a, b)| (a / b - 1.0).abs()).collect();
        let r = run(&cfg, f, width, 20.0, 0.02);
        let e = pulse_errors(&r, &full);
        eprintln!("modes {modes:?} tol {tol}: kept {:?}, {} DOF, {:.2} Newton iterations/step; frequency errors {:.2e}; tip flap, tip edge, root m_flap, root force, root moment {:?}",
            r.kept, r.dof, r.newton as f64 / r.tip_flap.len() as f64, ferr.iter().cloned().fold(0.0, f64::max), e.map(|x| format!("{x:.2e}")));
        // Reduced models take no more Newton iterations than the full one (measured 2.66-2.77 against 2.71).
        assert!((r.newton as f64) < 1.1 * full.newton as f64, "{} Newton iterations against the full model's {}", r.newton, full.newton);
        (r.dof, ferr, e)
    };
    // The paper's counts: the frequencies, the tip deflection and the root force hold 1 %; the root
    // moment is within 2.5 % (measured 1.46e-2: it misses 1 %, docs/reduced-models.md).
    let (dof, ferr, e_paper) = case("", 1e-2);
    assert_eq!(dof, 33);
    assert!(ferr.iter().all(|&x| x < 2e-3), "{ferr:?}");
    assert!(e_paper[0] < 5e-3 && e_paper[1] < 5e-3 && e_paper[3] < 1e-2, "{e_paper:?}");
    assert!(e_paper[2] < 2.5e-2 && e_paper[4] < 2.5e-2, "paper's counts, root moment: {e_paper:?} (measured 1.46e-2, 1.48e-2)");
    // One inner mode more meets 1 % in every output.
    let (dof, ferr, e) = case("4,12", 1e-2);
    assert_eq!(dof, 34);
    assert!(ferr.iter().all(|&x| x < 2e-3), "{ferr:?}");
    assert!(e.iter().all(|&x| x < 1e-2), "4 + 12: {e:?} (measured at most 5.3e-3)");
    // The decision's basis: `modes = "auto"` at either tolerance is no better a default than the
    // paper's counts on this blade (its estimate takes the loads within the 1.6 rad/s load band and
    // judges tip x̄1 and root F1 only; it keeps no inner mode). Measured: tip 2.4e-2 / 2.1e-2 and root
    // m_flap 1.34e-1 / 1.20e-1 against the paper's 2.7e-3 and 1.46e-2.
    for (tol, dofs) in [(1e-2, 26), (1e-3, 41)] {
        let (dof, _, e) = case("auto", tol);
        assert_eq!(dof, dofs);
        assert!(e[0] > e_paper[0] && e[2] > e_paper[2], "auto {tol}: {e:?} against the paper's counts {e_paper:?}");
    }
}

/// Which `modes_omega` for the NREL 5-MW blade (issue 18): over its operating speeds it does not matter.
/// With the modes built at 0, 0.6, 1.267 (rated) or 2 rad/s, the default model's 4 lowest fixed-base
/// frequencies at 0 to 2.5 rad/s are within 1e-3 of the full FE model's, from both models' modal
/// analyses (measured 4.2e-4 to 4.9e-4 by the speed watch's estimate, which the modal analyses confirm
/// here at the corners): the blade is stiff against its centrifugal load (the uniform blade of
/// `modes_speed.rs` at 12 rad/s is not), so the default, |rotor_speed0|, holds from standstill to
/// twice rated.
#[test]
fn modes_omega_does_not_matter_over_the_operating_speeds() {
    let full = Scene::new(&base(2, 10, Reduction::Full, "", 0.01)).unwrap();
    for mo in [0.0, 0.6, OMEGA, 2.0] {
        let s = Scene::new(&SceneConfig { modes_omega: Some(mo), ..base(2, 10, Reduction::FixedFixed, "", 0.01) }).unwrap();
        for w in [0.0, 0.8, OMEGA, 2.5] {
            let est = s.reduced_frequency_error(w).unwrap().unwrap();
            assert!(est < 1e-3, "modes at {mo} rad/s, Ω = {w}: estimated frequency error {est:.3e}");
            if (mo == 0.0 || mo == 2.0) && (w == 0.0 || w == 2.5) {
                let (f, r) = (full.fixed_base_modes(w).unwrap().0, s.fixed_base_modes(w).unwrap().0);
                let act = f.iter().zip(&r).take(4).map(|(f, r)| (r / f - 1.0).abs()).fold(0.0, f64::max);
                assert!(act < 1e-3, "modes at {mo} rad/s, Ω = {w}: frequency error {act:.3e} from the modal analyses");
            }
        }
    }
}
