//! A long step at high rotor speed (`scene::step_turn`): issue 18's fast rotation (12 rad/s, the
//! default model) at Δt = 0.04 s, 0.48 rad a step, grows an edgewise whirl with little numerical
//! damping (Newmark α = 0.05); the scene warns as soon as the rotor turns more than 0.3 rad a step
//! with such damping, or more than 0.5 rad with any, and a step that fails says why and what to
//! change instead of a bare Newton failure. At Δt = 0.02 s (0.24 rad a step), and at 0.04 s with
//! α = 0.08, it runs and says nothing.

use super::robustness::{Method, Model, SceneKind, setup};
use flexblade::scene::{Scene, SceneConfig};

/// Runs the fast rotation at `dt` (communication step `dt`) with Newmark's `alpha` to `t_end` or its
/// failure: (warnings, the failure's message).
fn run(dt: f64, alpha: f64, t_end: f64) -> (Vec<String>, Option<String>) {
    let s = setup(SceneKind::FastRotation, Model::FixedFixed, Method::Newmark, t_end);
    let mut scene = Scene::new(&SceneConfig { dt, alpha, ..s.cfg }).unwrap();
    let mut warnings = Vec::new();
    for k in 1..=(t_end / dt).round() as usize {
        let r = scene.advance(dt, &(s.inputs)(k as f64 * dt));
        warnings.extend(scene.take_messages().into_iter().filter(|m| m.starts_with("warning: the rotor turns")));
        if let Err(e) = r {
            return (warnings, Some(e.to_string()));
        }
    }
    (warnings, None)
}

#[test]
fn a_long_step_at_high_speed_is_named() {
    // α = 0.05 at 0.48 rad a step: warned once, with what to set instead. Measured: the run goes on
    // with the whirl growing (2.3 m edgewise at 40 s); should it fail, the message names the turn.
    let (warnings, failure) = run(0.04, 0.05, 30.0);
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    let w = &warnings[0];
    assert!(w.contains("0.48 rad a step") && w.contains("keep dt at most 0.24 rad over the highest rotor speed") && w.contains("alpha >= 0.08"), "{w}");
    if let Some(e) = failure {
        assert!(e.contains("Newton") && e.contains("rad a step"), "{e}");
    }
    // 0.96 rad a step: warned whatever the damping (α = 0.3 whirls to 9 m edgewise there).
    let (warnings, _) = run(0.08, 0.3, 6.0);
    assert!(warnings.len() == 1 && warnings[0].contains("beyond 0.5 rad a step"), "{warnings:?}");
    for (dt, alpha) in [(0.02, 0.08), (0.04, 0.08)] {
        let (warnings, failure) = run(dt, alpha, 30.0);
        assert!(warnings.is_empty() && failure.is_none(), "dt {dt}, alpha {alpha}: {warnings:?} {failure:?}");
    }
}

/// Tip deflections (flapwise, edgewise) at every communication point of the fast rotation run at
/// `dt` to 30 s with the given model and Newmark α = 0.08; None if a step failed.
fn tips(model: Model, dt: f64) -> Option<Vec<[f64; 2]>> {
    let s = setup(SceneKind::FastRotation, model, Method::Newmark, 30.0);
    let mut scene = Scene::new(&SceneConfig { dt, alpha: 0.08, ..s.cfg }).unwrap();
    let mut out = Vec::new();
    for k in 1..=(30.0 / dt).round() as usize {
        scene.advance(dt, &(s.inputs)(k as f64 * dt)).ok()?;
        let lm = scene.loads_and_motion();
        out.push([lm.tip_flap, lm.tip_edge]);
    }
    Some(out)
}

#[test]
fn frames_from_step_mean_velocities_hold_the_long_step() {
    // Issue 18: at Δt = 0.04 s (0.48 rad a step) the frames took their origin velocity and ω from
    // the constrained boundary nodes' velocities, whose alternating error fed back until the
    // edgewise tip deflection grew to 15 m and Newton failed at 21.9 s (full model). From the
    // step-mean velocities (`System::frame_velocities`) both models run to 30 s, the edgewise
    // ringing decays, and the flapwise tip follows the run at half the step.
    for model in [Model::Full, Model::FixedFixed] {
        let long = tips(model, 0.04).unwrap_or_else(|| panic!("{model:?}: the long step failed"));
        let short = tips(model, 0.02).unwrap_or_else(|| panic!("{model:?}: the short step failed"));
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
