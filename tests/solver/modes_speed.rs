//! The reduced model at rotor speeds other than its modes' (`modes_omega`, issue 18): the estimate of
//! its frequency error (`cms::speed`) against the full FE model, the warning when the running speed
//! leaves the accurate range, and the time response at the modes' own speed.

use flexblade::beam::UniformBlade;
use flexblade::scene::{BladeSource, Inputs, Integrator, Reduction, RootJoint, Scene, SceneConfig};

/// Issue 18's fast-rotation blade (L = 31.623 m, μ = 100 kg/m, E I flap 1e8, edge 1e9, G J 1e7).
fn blade_scene(joint: RootJoint, reduction: Reduction, modes_omega: Option<f64>) -> SceneConfig {
    let u = UniformBlade { length: 31.623, area: 0.1, i1: 0.1, i2: 0.01, k: 1e7 / (1e10 / 2.6), twist: 0.0, e: 1e10, g: 1e10 / 2.6, rho: 1000.0 };
    SceneConfig { blade: BladeSource::Uniform(u), root_joint: joint, scene_load: false, load_radius: 31.623, reduction, modes_omega, ..SceneConfig::default() }
}

/// The largest relative deviation of the reduced model's 4 lowest flexible fixed-base frequencies
/// from the full FE model's at Ω, from both models' modal analyses.
fn actual_error(modes_omega: f64, omega: f64) -> f64 {
    let full = Scene::new(&blade_scene(RootJoint::Clamped, Reduction::Full, None)).unwrap().fixed_base_modes(omega).unwrap().0;
    let red = Scene::new(&blade_scene(RootJoint::Clamped, Reduction::FixedFixed, Some(modes_omega))).unwrap().fixed_base_modes(omega).unwrap().0;
    full.iter().zip(&red).take(4).map(|(f, r)| r / f - 1.0).fold(0.0, f64::max)
}

/// The estimate against the two modal analyses, modes built at 0 and at 12 rad/s, at speeds from 0 to
/// 30 rad/s: within 30 % of the actual error plus 2e-4 (measured: at 0 3.8e-4 against 3.8e-4; at 12,
/// modes at 0, 1.6e-3 against 1.4e-3; at 30, 2.6e-2 against 2.3e-2).
#[test]
fn the_estimate_tracks_the_full_model() {
    for mo in [0.0, 12.0] {
        let s = Scene::new(&blade_scene(RootJoint::Clamped, Reduction::FixedFixed, Some(mo))).unwrap();
        for omega in [0.0, 6.0, 12.0, 20.0, 30.0] {
            let est = s.reduced_frequency_error(omega).unwrap().unwrap();
            let act = actual_error(mo, omega);
            eprintln!("modes at {mo}, Ω = {omega}: estimate {est:.3e}, actual {act:.3e}");
            assert!((est - act).abs() <= 0.3 * act + 2e-4, "modes at {mo}, Ω = {omega}: estimate {est:.3e} against {act:.3e}");
        }
    }
}

/// Spinning the blade up to 40 rad/s with modes built at standstill: a warning names the speed, the
/// range and the remedies once the speed passes the edge of the range (where the actual error is 1 %
/// within its estimate's accuracy). Spun to 12 rad/s with the modes built there, nothing is logged;
/// built at 40 rad/s, the 12 + 3 modes miss 1 % at their own speed already (the error at high speed
/// is the basis's, whatever modes_omega: 2.3e-2 at 30 rad/s with modes at 0 or 12), and that is said
/// when the scene is built. A full FE model checks nothing.
#[test]
fn leaving_the_accurate_range_is_logged() {
    let run = |cfg: &SceneConfig, top: f64| {
        let mut s = Scene::new(cfg).unwrap();
        let built: Vec<String> = s.take_messages().into_iter().filter(|m| m.starts_with("warning")).collect();
        for k in 1..=400 {
            let t = k as f64 * 0.01;
            s.advance(0.01, &Inputs { rotor_speed_in: top * 0.5 * (1.0 - (std::f64::consts::PI * (t / 4.0).min(1.0)).cos()), ..Inputs::default() }).unwrap();
        }
        (built, s.take_messages(), s.accurate_speeds())
    };
    let cfg = |mo| SceneConfig { dt: 0.005, integrator: Integrator::GeneralizedAlpha, rho_inf: 0.9, ..blade_scene(RootJoint::PrescribedSpeed, Reduction::FixedFixed, mo) };
    let (_, msgs, range) = run(&cfg(None), 40.0);
    let warnings: Vec<&String> = msgs.iter().filter(|m| m.starts_with("warning: the rotor speed")).collect();
    assert_eq!(warnings.len(), 1, "one warning expected: {msgs:?}");
    assert!(warnings[0].contains("modes_omega = 0.000") && warnings[0].contains("set modes_omega near"), "{}", warnings[0]);
    let (_, hi) = range.unwrap();
    let act = actual_error(0.0, hi);
    eprintln!("warning: {}; the range ends at {hi:.2} rad/s, where the actual error is {act:.3e}", warnings[0]);
    assert!((0.007..0.013).contains(&act), "the range ends at {hi} rad/s with an actual error {act}");
    let (built, msgs, _) = run(&cfg(Some(12.0)), 12.0);
    assert!(built.is_empty() && !msgs.iter().any(|m| m.starts_with("warning")), "{built:?} {msgs:?}");
    let (built, _, _) = run(&cfg(Some(40.0)), 1.0);
    assert!(built.len() == 1 && built[0].contains("at modes_omega = 40.000 rad/s itself") && built[0].contains("keep more modes"), "{built:?}");
    let full = Scene::new(&SceneConfig { reduction: Reduction::Full, ..cfg(None) }).unwrap();
    assert!(full.accurate_speeds().is_none() && full.reduced_frequency_error(1.0).is_none());
}

/// A first step that fails at the modes' own speed (Newton capped at one iteration) is not blamed on
/// the speed: the accurate range is then the point modes_omega, and the speed, equal to it give or
/// take round-off (read from the coned root triad at azimuth 2π/3), was reported outside
/// "[1.190, 1.190] rad/s" (the turbine at 10 m/s).
#[test]
fn a_failure_at_the_modes_own_speed_does_not_blame_the_speed() {
    let cfg = SceneConfig { rotor_speed0: 12.0, max_iterations: 1, precone: -0.0436, azimuth0: 2.0944, ..blade_scene(RootJoint::PrescribedSpeed, Reduction::FixedFixed, Some(12.0)) };
    let mut s = Scene::new(&cfg).unwrap();
    let err = s.advance(0.01, &Inputs { rotor_speed_in: 12.0, ..Inputs::default() }).unwrap_err().to_string();
    assert!(err.contains("Newton did not converge") && !err.contains("outside the range"), "{err}");
}

/// A basis that misses 1 % at its own speed (the 12 + 3 modes built at 40 rad/s) has no accurate range:
/// the watch evaluates nothing after the build (it probed and bisected for a range before: 17 modal
/// analyses of the full FE model for the paper's fixed-free model of Section 5), and a step that fails
/// (Newton capped at one iteration) names the basis's own error and what to change.
#[test]
fn a_basis_that_misses_at_its_own_speed_is_not_watched_and_a_failure_names_it() {
    let cfg = SceneConfig { dt: 0.005, ..blade_scene(RootJoint::PrescribedSpeed, Reduction::FixedFixed, Some(40.0)) };
    let mut s = Scene::new(&cfg).unwrap();
    let built = s.speed_estimates().unwrap();
    for k in 1..=100 {
        s.advance(0.01, &Inputs { rotor_speed_in: 0.1 * k as f64, ..Inputs::default() }).unwrap();
    }
    assert_eq!(s.speed_estimates().unwrap(), built, "the watch evaluated estimates for a basis with no accurate range");
    let mut capped = Scene::new(&SceneConfig { max_iterations: 1, rotor_speed0: 40.0, ..cfg }).unwrap();
    let err = capped.advance(0.01, &Inputs { rotor_speed_in: 40.0, ..Inputs::default() }).unwrap_err().to_string();
    assert!(err.contains("Newton") && err.contains("even at modes_omega = 40.000 rad/s") && err.contains("keep more modes") && !err.contains("outside the range"), "{err}");
}

/// The default model's modes default to |rotor_speed0| without the scene load and to Omega_n with it
/// (the Section 5 scene).
#[test]
fn modes_are_built_at_the_scene_speed() {
    let speed = |cfg: &SceneConfig| cfg.modes_speed();
    assert_eq!(speed(&SceneConfig::default()), 1.6);
    assert_eq!(speed(&SceneConfig { scene_load: false, rotor_speed0: -3.0, ..SceneConfig::default() }), 3.0);
    assert_eq!(speed(&SceneConfig { scene_load: false, rotor_speed0: -3.0, modes_omega: Some(0.5), ..SceneConfig::default() }), 0.5);
}

/// The speed watch evaluates a few estimates per run whatever the speed does: on issue 18's blade with
/// G J = 1e5, modes at 12 rad/s, driven from 0 to 12 rad/s over 5 s and held to 10 s, at most 20 for
/// the fixed-fixed and the fixed-free model (measured 10 each). A speed between a known edge's good
/// and bad sides re-probed and bisected at every step before: 1914 estimates for the fixed-fixed model,
/// 32 s of the robustness matrix's soft-torsion row (1.4 s now).
#[test]
fn the_speed_watch_evaluates_a_few_estimates_per_run() {
    let u = UniformBlade { length: 31.623, area: 0.1, i1: 0.1, i2: 0.01, k: 1e5 / (1e10 / 2.6), twist: 0.0, e: 1e10, g: 1e10 / 2.6, rho: 1000.0 };
    for reduction in [Reduction::FixedFixed, Reduction::FixedFree] {
        let cfg = SceneConfig { blade: BladeSource::Uniform(u.clone()), root_joint: RootJoint::PrescribedSpeed, scene_load: false, load_radius: 31.623, dt: 0.005, modes_omega: Some(12.0), reduction, ..SceneConfig::default() };
        let mut s = Scene::new(&cfg).unwrap();
        for k in 1..=1000 {
            let t = k as f64 * 0.01;
            s.advance(0.01, &Inputs { rotor_speed_in: 12.0 * (t / 5.0).min(1.0), ..Inputs::default() }).unwrap();
        }
        let n = s.speed_estimates().unwrap();
        eprintln!("{reduction:?}: {n} estimates");
        assert!(n <= 20, "{reduction:?}: the speed watch evaluated {n} estimates over a 10 s run");
    }
}

/// A fixed-free model's error lies at its joined interface, which the interior residual does not see
/// (on the soft-torsion blade, G J = 1e5, at 12 rad/s the estimate read 1e-4 where the first flap
/// frequency is 4.5 % high): it is judged against the full FE model's fixed-base modes. Against both
/// models' modal analyses from two separately built scenes, the 4 lowest flexible modes and those
/// below 3 Ω, index by index (Rayleigh-Ritz: the reduced model's lie above): equal to 1e-9, at 0, 6 and
/// 12 rad/s, for G J = 1e7 and 1e5; and on the soft blade at its modes' speed the scene says so when it
/// is built ("keep more modes").
#[test]
fn a_fixed_free_model_is_judged_against_the_full_model() {
    for gj in [1e7, 1e5] {
        let cfg = |reduction| {
            let u = UniformBlade { length: 31.623, area: 0.1, i1: 0.1, i2: 0.01, k: gj / (1e10 / 2.6), twist: 0.0, e: 1e10, g: 1e10 / 2.6, rho: 1000.0 };
            SceneConfig { blade: BladeSource::Uniform(u), reduction, modes_omega: Some(12.0), ..blade_scene(RootJoint::Clamped, reduction, None) }
        };
        let mut red = Scene::new(&cfg(Reduction::FixedFree)).unwrap();
        let full = Scene::new(&cfg(Reduction::Full)).unwrap();
        for omega in [0.0, 6.0, 12.0] {
            let (fe, fr) = (full.fixed_base_modes(omega).unwrap().0, red.fixed_base_modes(omega).unwrap().0);
            let top = fe.iter().copied().fold(0.0, f64::max);
            let flexible: Vec<usize> = (0..fe.len()).filter(|&j| fe[j] > 1e-6 * top).collect();
            let judged: Vec<usize> = flexible.iter().enumerate().take_while(|&(rank, &j)| rank < 4 || (fe[j] <= 3.0 * omega && rank < 12)).map(|(_, &j)| j).collect();
            let actual = judged.iter().map(|&j| fr[j] / fe[j] - 1.0).fold(0.0, f64::max);
            let error = red.reduced_frequency_error(omega).unwrap().unwrap();
            eprintln!("G J = {gj:e}, Ω = {omega}: error {error:.4e}, from the two modal analyses {actual:.4e} ({} modes)", judged.len());
            assert!((error - actual).abs() <= 1e-9, "G J = {gj:e}, Ω = {omega}: {error:e} against {actual:e}");
        }
        let warned = red.take_messages().into_iter().any(|m| m.starts_with("warning: at modes_omega = 12.000 rad/s itself") && m.contains("keep more modes"));
        let at_12 = red.reduced_frequency_error(12.0).unwrap().unwrap();
        assert_eq!(warned, at_12 > 0.01, "G J = {gj:e}: error {at_12:e} at its modes' speed, warned: {warned}");
        if gj == 1e5 {
            assert!(at_12 > 0.04, "the soft blade's fixed-free model at 12 rad/s: {at_12:e} (4.5 % measured in the time domain's frequency)");
        }
    }
}
