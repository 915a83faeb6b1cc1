//! A long step at high rotor speed (`scene::step_turn`): issue 18's fast rotation (12 rad/s, the
//! default model) holds with Newmark's α ≥ 0.01 up to 0.72 rad a step and grows slowly with
//! generalized-α at ρ∞ > 0 from about 0.1 rad a step on several substructures; the scene warns once
//! the rotor turns further a step than its damping was measured to hold, and a step that fails says
//! why and what to change instead of a bare Newton failure.

use super::robustness::{Method, Model, SceneKind, setup};
use flexblade::scene::{Integrator, Scene, SceneConfig};

/// What a run of the fast rotation gives: the long-step warnings, the failure's message, and the tip
/// deflections (flapwise, edgewise) at every communication point up to the end or the failure.
struct Run {
    warnings: Vec<String>,
    failure: Option<String>,
    tips: Vec<[f64; 2]>,
}

/// Runs the fast rotation with `model` at `dt` (communication step `dt`) and Newmark's `alpha` to
/// `t_end` or its failure.
fn run(model: Model, dt: f64, alpha: f64, t_end: f64) -> Run {
    run_with(model, dt, |c| SceneConfig { alpha, ..c }, t_end)
}

/// `run` with the configuration changed by `set`.
fn run_with(model: Model, dt: f64, set: impl Fn(SceneConfig) -> SceneConfig, t_end: f64) -> Run {
    let s = setup(SceneKind::FastRotation, model, Method::Newmark, t_end);
    let mut scene = Scene::new(&set(SceneConfig { dt, ..s.cfg.clone() })).unwrap();
    let mut r = Run { warnings: Vec::new(), failure: None, tips: Vec::new() };
    for k in 1..=(t_end / dt).round() as usize {
        let step = scene.advance(dt, &(s.inputs)(k as f64 * dt));
        r.warnings.extend(scene.take_messages().into_iter().filter(|m| m.starts_with("warning: the rotor turns") && m.contains("rad a step")));
        if let Err(e) = step {
            r.failure = Some(e.to_string());
            break;
        }
        let lm = scene.loads_and_motion();
        r.tips.push([lm.tip_flap, lm.tip_edge]);
    }
    r
}

#[test]
fn a_long_step_at_high_speed_is_named() {
    // Generalized-α at ρ∞ = 0.852 on 2 x 10 at 0.24 rad a step: warned once, with what to set
    // instead. Measured: the run goes on with the edgewise vibration growing (by 37 % over 75 s).
    let Run { warnings, failure, .. } = run_with(Model::FixedFixed, 0.02, |c| SceneConfig { integrator: Integrator::GeneralizedAlpha, rho_inf: 0.852, ..c }, 6.0);
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    let w = &warnings[0];
    assert!(w.contains("0.24 rad a step") && w.contains("beyond 0.1 rad a step generalized-alpha") && w.contains("keep dt at most 0.75 rad over the highest rotor speed") && w.contains("rho_inf = 0"), "{w}");
    assert!(failure.is_none(), "{failure:?}");
    // 0.96 rad a step: warned whatever the damping (α = 0.3 whirls to 9 m edgewise there).
    let warnings = run(Model::FixedFixed, 0.08, 0.3, 6.0).warnings;
    assert!(warnings.len() == 1 && warnings[0].contains("beyond 0.75 rad a step"), "{warnings:?}");
    // α = 0 at 0.48 rad a step: warned (it failed at 33.8 s).
    let warnings = run(Model::FixedFixed, 0.04, 0.0, 6.0).warnings;
    assert!(warnings.len() == 1 && warnings[0].contains("steps without numerical damping were measured unstable"), "{warnings:?}");
    // Newmark with little damping holds long steps since the frames' step means: silent, and the
    // edgewise vibration that the spin-up leaves decays (the last 5 s below the 10-15 s window).
    for (dt, alpha) in [(0.04, 0.01), (0.04, 0.05), (0.06, 0.05), (0.02, 0.08)] {
        let Run { warnings, failure, tips } = run(Model::FixedFixed, dt, alpha, 30.0);
        assert!(warnings.is_empty() && failure.is_none(), "dt {dt}, alpha {alpha}: {warnings:?} {failure:?}");
        let peak = |from: f64, to: f64| tips.iter().enumerate().filter(|(k, _)| ((k + 1) as f64 * dt) > from && ((k + 1) as f64 * dt) <= to).map(|(_, t)| t[1].abs()).fold(0.0, f64::max);
        let (early, late) = (peak(10.0, 15.0), peak(25.0, 30.0));
        assert!(late < early, "dt {dt}, alpha {alpha}: the edgewise vibration grew from {early:.3e} m (10-15 s) to {late:.3e} m (25-30 s)");
    }
}

#[test]
fn frames_from_step_mean_velocities_hold_the_long_step() {
    // Issue 18: at Δt = 0.04 s (0.48 rad a step) the frames took their origin velocity and ω from
    // the constrained boundary nodes' velocities, whose alternating error fed back until the
    // edgewise tip deflection grew to 15 m and Newton failed at 21.9 s (full model). From the
    // step-mean velocities (`System::frame_velocities`) both models run to 30 s, the edgewise
    // ringing decays, and the flapwise tip follows the run at half the step.
    for model in [Model::Full, Model::FixedFixed] {
        let tips = |dt: f64| {
            let r = run(model, dt, 0.08, 30.0);
            assert!(r.failure.is_none(), "{model:?}: dt {dt} s failed: {:?}", r.failure);
            r.tips
        };
        let (long, short) = (tips(0.04), tips(0.02));
        // The edgewise deflection is the spin-up's lag (1.4 m) and its ringing at about the rotor
        // speed, whose phase the longer step shifts (Newmark's period error, (ω Δt)²/12 a period);
        // the flapwise one is the 2 kN pulse's (7 mm). So the peaks are compared, not the samples.
        let peak = |r: &[[f64; 2]], c: usize| r.iter().map(|t| t[c].abs()).fold(0.0, f64::max);
        let (edge, flap) = (peak(&long, 1) / peak(&short, 1) - 1.0, peak(&long, 0) / peak(&short, 0) - 1.0);
        let edge_late = peak(&long[long.len() - 50..], 1) / peak(&long, 1);
        eprintln!("{model:?}: peaks against dt 0.02 s: edge {edge:+.3e}, flap {flap:+.3e}; edge in the last 2 s {edge_late:.3e} of its peak");
        assert!(edge.abs() < 0.03 && flap.abs() < 0.1, "{model:?}: peaks at dt 0.04 s off those at 0.02 s by {edge:+.3e} (edge), {flap:+.3e} (flap)");
        assert!(edge_late < 0.01, "{model:?}: the edgewise ringing did not decay ({edge_late:.3e} of its peak in the last 2 s)");
    }
}

/// The inputs at time t of the fast rotation held at `omega` from the start: the prescribed speed
/// and the scene's 2 kN tip pulse, moved to 1 s.
fn constant_speed(t: f64, omega: f64) -> flexblade::scene::Inputs {
    let f = if t > 1.0 + 1e-9 && t <= 1.05 + 1e-9 { 2000.0 } else { 0.0 };
    flexblade::scene::Inputs { f_ext: [f, 0.0, 0.0], rotor_speed_in: omega, ..flexblade::scene::Inputs::default() }
}

#[test]
fn the_undamped_step_holds_the_root_nodes_alternation() {
    // Issue 18 at α = 0 (the trapezoidal rule): one substructure of 20 elements at a constant
    // 12 rad/s from the start (whose impulsive start leaves a 0.43 m edgewise vibration that nothing
    // damps), the fast rotation's 2 kN tip pulse at 1 s, Δt = 5e-3 s. The frames' twist rate was
    // read from the root node's angular velocity at the step's end, which carries the index-3 step's
    // undamped alternation; that alternation grew until Newton failed (at 44.7 s in this run). From
    // the step mean (`System::root_spin_mean`) it runs, and with nothing to damp it the edgewise
    // amplitude holds: 55-60 s against 10-15 s within 2 % (measured 0.6 %).
    let s = setup(SceneKind::FastRotation, Model::Full, Method::Newmark, 60.0);
    let dt = 0.005;
    let cfg = SceneConfig { dt, alpha: 0.0, substructures: 1, elements: 20, rotor_speed0: 12.0, ..s.cfg };
    let mut scene = Scene::new(&cfg).unwrap();
    let (mut early, mut late) = (0.0_f64, 0.0_f64);
    for k in 1..=(60.0 / dt).round() as usize {
        let t = k as f64 * dt;
        scene.advance(dt, &constant_speed(t, 12.0)).unwrap_or_else(|e| panic!("t = {t:.3} s: {e}"));
        let edge = scene.loads_and_motion().tip_edge.abs();
        if (10.0..15.0).contains(&t) {
            early = early.max(edge);
        } else if t >= 55.0 {
            late = late.max(edge);
        }
    }
    eprintln!("edgewise amplitude: {early:.5e} m at 10-15 s, {late:.5e} m at 55-60 s");
    assert!(early > 0.3 && (late / early - 1.0).abs() < 0.02, "edgewise amplitude {early:.4e} m at 10-15 s, {late:.4e} m at 55-60 s");
}

#[test]
fn an_undamped_turning_rotor_is_named() {
    // Without numerical damping (or with generalized-α's little at ρ∞ > 0.9) a turning rotor's run
    // grows slowly and fails after minutes (`scene::undamped`); the scene warns once the rotor
    // passes 1.5 rad/s, and a failing step says so. The default model at a constant 12 rad/s from the start with the tip pulse at 1 s
    // is a case that fails early (measured: Newton fails at 8.1 s).
    let s = setup(SceneKind::FastRotation, Model::FixedFixed, Method::Newmark, 10.0);
    let undamped = |m: &str| m.contains("without numerical damping") && m.contains("alpha >= 0.02") && m.contains("rho_inf <= 0.852");
    let dt = 0.005;
    let run = |cfg: SceneConfig, t_end: f64| {
        let mut scene = Scene::new(&cfg).unwrap();
        let (mut warnings, mut failure) = (Vec::new(), None);
        for k in 1..=(t_end / dt).round() as usize {
            let t = k as f64 * dt;
            let step = scene.advance(dt, &constant_speed(t, cfg.rotor_speed0));
            warnings.extend(scene.take_messages().into_iter().filter(|m| m.starts_with("warning") && undamped(m)));
            if let Err(e) = step {
                failure = Some(e.to_string());
                break;
            }
        }
        (warnings, failure)
    };
    let fast = SceneConfig { dt, rotor_speed0: 12.0, ..s.cfg.clone() };
    let (warnings, failure) = run(SceneConfig { alpha: 0.0, ..fast.clone() }, 10.0);
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(warnings[0].contains("12.000 rad/s"), "{}", warnings[0]);
    let failure = failure.expect("the undamped default model at 12 rad/s was measured to fail at 8.1 s");
    assert!(failure.contains("Newton") && undamped(&failure), "{failure}");
    // Generalized-α above ρ∞ = 0.9 is warned (0.96 failed after 240 s), 0.852 not; nor α = 0.02, nor
    // a slow rotor.
    let ga = |rho_inf: f64| SceneConfig { integrator: flexblade::scene::Integrator::GeneralizedAlpha, rho_inf, ..fast.clone() };
    assert_eq!(run(ga(0.96), 0.1).0.len(), 1);
    assert!(run(ga(0.852), 0.1).0.is_empty());
    assert!(run(SceneConfig { alpha: 0.02, ..fast.clone() }, 0.1).0.is_empty());
    assert!(run(SceneConfig { alpha: 0.0, rotor_speed0: 1.0, ..fast }, 0.1).0.is_empty());
}

#[test]
fn a_steady_start_holds_the_spinning_blade_still() {
    // `steady_start`: issue 18's blade held at a constant 12 rad/s from its steady state. Its stretch
    // is the spinning rod's, E A u'' + μ Ω² (r + u) = 0, u(0) = u'(L) = 0: u(L) = tan(kL)/k − L with
    // k = Ω √(μ / E A) (0.1527 m; the FE model's within 0.1 %, measured 3e-6; the default model's
    // within its 1 %). Started undeformed instead it rings axially by 0.30 m (peak to peak) and
    // edgewise by 0.43 m, undamped at α = 0; from the steady state both stay below 1e-4 m over 3 s,
    // on one substructure, 2 x 10 and the default model.
    let (omega, dt, length) = (12.0, 0.005, 31.623);
    let k = omega * (100.0_f64 / 1e9).sqrt();
    let stretch = (k * length).tan() / k - length;
    for (model, substructures, elements) in [(Model::Full, 1, 20), (Model::Full, 2, 10), (Model::FixedFixed, 2, 10)] {
        let base = setup(SceneKind::FastRotation, model, Method::Newmark, 3.0).cfg;
        let cfg = SceneConfig { dt, alpha: 0.0, substructures, elements, rotor_speed0: omega, steady_start: true, ..base };
        let mut scene = Scene::new(&cfg).unwrap();
        let radial = |sc: &Scene| {
            let t = sc.loads_and_motion().tip;
            (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt() - length
        };
        let at_start = radial(&scene);
        // The default model's axial shape is its modes' (0.42 % measured): its 1 % accuracy.
        let tol = if model == Model::Full { 1e-3 } else { 1e-2 };
        assert!((at_start / stretch - 1.0).abs() < tol, "{model:?} {substructures} x {elements}: stretch {at_start:.6e} m against {stretch:.6e} m");
        let (mut ring, mut edge) = (0.0_f64, 0.0_f64);
        for _ in 0..(3.0 / dt) as usize {
            scene.advance(dt, &flexblade::scene::Inputs { rotor_speed_in: omega, ..flexblade::scene::Inputs::default() }).unwrap();
            ring = ring.max((radial(&scene) - at_start).abs());
            edge = edge.max(scene.loads_and_motion().tip_edge.abs());
        }
        eprintln!("{model:?} {substructures} x {elements}: stretch {at_start:.6e} m (rod {stretch:.6e}), axial ringing {ring:.2e} m, edge {edge:.2e} m");
        assert!(ring < 1e-4 && edge < 1e-4, "{model:?} {substructures} x {elements}: axial ringing {ring:.3e} m, edgewise {edge:.3e} m");
    }
    // A hinge has no steady state under a torque: refused, naming the parameter.
    let hinge = SceneConfig { steady_start: true, root_joint: flexblade::scene::RootJoint::Hinge, ..SceneConfig::default() };
    let e = Scene::new(&hinge).err().expect("a hinged steady start is refused").to_string();
    assert!(e.contains("steady_start") && e.contains("hinge"), "{e}");
}
