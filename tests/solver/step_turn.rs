//! A long step at high rotor speed (`scene::step_turn`): issue 18's fast rotation (12 rad/s, the
//! default model, Newmark α = 0.08) at Δt = 0.04 s, 0.48 rad a step, goes unstable; the scene warns
//! as soon as the rotor turns more than 0.3 rad a step, and the step that fails says why and what to
//! change instead of a bare Newton failure. At Δt = 0.02 s (0.24 rad a step) it runs and says nothing.

use super::robustness::{Method, Model, SceneKind, setup};
use flexblade::scene::{Scene, SceneConfig};

/// Runs the fast rotation at `dt` (communication step `dt`) to 30 s or its failure: (warnings, the
/// failure's message).
fn run(dt: f64) -> (Vec<String>, Option<String>) {
    let s = setup(SceneKind::FastRotation, Model::FixedFixed, Method::Newmark, 30.0);
    let mut scene = Scene::new(&SceneConfig { dt, alpha: 0.08, ..s.cfg }).unwrap();
    let mut warnings = Vec::new();
    for k in 1..=(30.0 / dt).round() as usize {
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
    let (warnings, failure) = run(0.04);
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(warnings[0].contains("keep dt at most 0.24 rad over the highest rotor speed") && warnings[0].contains("alpha >= 0.3"), "{}", warnings[0]);
    // Measured: Newton fails at 21.88 s, and the message names the turn per step (0.48 rad). Should
    // the instability be cured, the run ends without a failure, which is no reason to fail here.
    if let Some(e) = failure {
        assert!(e.contains("Newton") && e.contains("rad a step"), "{e}");
    }
    let (warnings, failure) = run(0.02);
    assert!(warnings.is_empty() && failure.is_none(), "{warnings:?} {failure:?}");
}
