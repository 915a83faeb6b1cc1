//! The `pitch` input: the root held at R_hub · R_x3(pitch).
//!
//! References: the unpitched model's linear static solution (Zᵀ Ke Z q = Zᵀ f as in
//! `examples/static_tip.rs`) turned by the pitch — at pitch π/2 a fixed-frame force along x̄1 is, in
//! the blade's axes, a force along −x2, and the deflection turns back by R_x3(π/2); and a rigid
//! rotation: a slow pitch ramp without load leaves the blade undeformed with its frames turned by
//! the pitch.

use flexblade::scene::{Inputs, RootJoint, Scene, SceneConfig};
use nalgebra::Vector3;
use std::f64::consts::FRAC_PI_2;

fn clamped() -> SceneConfig {
    SceneConfig { root_joint: RootJoint::Clamped, scene_load: false, damping_ratio: 0.1, damping_omega: 4.65, ..SceneConfig::full_fe() }
}

/// Linear static tip displacement (fixed frame) of the unpitched blade under force `f` at load_radius.
fn static_tip(f: [f64; 3]) -> Vector3<f64> {
    Scene::new(&clamped()).unwrap().linear_static_tip(f).unwrap()
}

#[test]
fn pitch_a_quarter_turn_exchanges_flap_and_edge() {
    let force = 1.0e3;
    let mut scene = Scene::new(&clamped()).unwrap();
    let inputs = Inputs { f_ext: [force, 0.0, 0.0], pitch: FRAC_PI_2, ..Inputs::default() };
    scene.set_initial_inputs(&inputs).unwrap();
    let tip0 = Vector3::from(scene.outputs().tip);
    scene.advance(30.0, &inputs).unwrap();
    let d = Vector3::from(scene.outputs().tip) - tip0;
    // In the blade's axes x̄1 is −x2: the unpitched deflection under −F x̄2, turned by R_x3(π/2).
    let u = static_tip([0.0, -force, 0.0]);
    let expected = Vector3::new(-u[1], u[0], u[2]);
    assert!(expected[0] > 0.0, "{expected}");
    assert!((d[0] - expected[0]).abs() <= 1e-3 * expected[0], "{d} vs {expected}");
    assert!((d[1] - expected[1]).abs() <= 1e-3 * expected[0], "{d} vs {expected}");
}

#[test]
fn a_slow_pitch_ramp_turns_the_blade_rigidly() {
    let mut scene = Scene::new(&clamped()).unwrap();
    let target = 0.5;
    // 0 to 0.5 rad over 10 s in 0.1 s steps (interpolated inside each), then held for 20 s.
    for k in 1..=100 {
        scene.advance(0.1, &Inputs { pitch: target * k as f64 / 100.0, ..Inputs::default() }).unwrap();
    }
    scene.advance(20.0, &Inputs { pitch: target, ..Inputs::default() }).unwrap();
    let o = scene.outputs();
    assert!(o.strain_energy < 1e-8, "strain energy {} J", o.strain_energy);
    for f in &o.frames {
        assert!((Vector3::from(f.theta) - Vector3::new(0.0, 0.0, target)).norm() < 1e-6, "{f:?}");
    }
    // The tip stays on the blade axis.
    let length = scene.blade().length();
    assert!((Vector3::from(o.tip) - Vector3::new(0.0, 0.0, length)).norm() < 1e-6 * length, "{:?}", o.tip);
}
