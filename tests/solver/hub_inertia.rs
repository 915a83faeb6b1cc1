//! `hub_inertia`: a rigid hub of inertia J about x̄1 that turns with the blade root on the hinge.
//!
//! References, independent of the model's hub terms:
//! - the rigid rotor: the Section 5 speed-up phase turns blade and hub together, so ω1(10 s) is the
//!   load's angular impulse over I_b + J (within the tolerance the J = 0 Section 5 test allows for
//!   the flexible blade's lag), and H1 (hub included) is that angular impulse (a conservation law);
//! - conservation: a blade spinning freely on the hinge with the hub, shaken by gravity along x̄1 (which
//!   exerts no moment about x̄1), keeps H1 = J ω_hub + H1_blade while the flap motion trades angular
//!   momentum between the blade and the hub;
//! - energy: with α = 0 the kinetic energy (the hub's ½ J ω² included) plus the strain energy equals
//!   the work of the load.

use flexblade::scene::{Inputs, Outputs, RootJoint, Scene, SceneConfig};

fn run(cfg: &SceneConfig, steps: usize, dt: f64) -> Vec<Outputs> {
    let mut scene = Scene::new(cfg).unwrap_or_else(|e| panic!("scene: {e}"));
    let mut out = vec![scene.outputs()];
    for _ in 0..steps {
        scene.advance(dt, &Inputs::default()).unwrap_or_else(|e| panic!("step to {} s failed: {e}", scene.time() + dt));
        out.push(scene.outputs());
    }
    out
}

/// ∫ (x̄_load × F̄) · ē1 dt over the run (trapezoid), the load's angular impulse about the hinge.
fn angular_impulse(r: &[Outputs]) -> f64 {
    let moment = |o: &Outputs| o.load_point[1] * o.load_force[2] - o.load_point[2] * o.load_force[1];
    r.windows(2).map(|w| 0.5 * (moment(&w[0]) + moment(&w[1])) * (w[1].time - w[0].time)).sum()
}

/// The Section 5 blade's rigid inertia about x̄1 (the J = 0 scene's `blade.inertia_x1`).
fn blade_inertia(cfg: &SceneConfig) -> f64 {
    Scene::new(&SceneConfig { hub_inertia: 0.0, ..cfg.clone() }).unwrap().outputs().inertia_x1
}

#[test]
fn speed_up_turns_blade_and_hub_as_one_rigid_rotor() {
    // The Section 5 J = 0 test accepts ω1(10 s) in [1.57, 1.63] around the rigid 1.6 rad/s: ±1.875 %.
    for (name, base) in [("fixed-fixed 3+12", SceneConfig::default()), ("full FE", SceneConfig::full_fe())] {
        let ib = blade_inertia(&base);
        for factor in [1.0, 3.0] {
            let j = factor * ib;
            let cfg = SceneConfig { hub_inertia: j, ..base.clone() };
            let r = run(&cfg, 500, 0.02);
            let end = r.last().unwrap();
            assert!((end.time - 10.0).abs() < 1e-9);
            assert!((r[0].inertia_x1 - (ib + j)).abs() < 1e-9 * (ib + j), "inertia_x1 {} against I_b + J {}", r[0].inertia_x1, ib + j);
            let impulse = angular_impulse(&r);
            let rigid = impulse / (ib + j);
            let h1 = end.angular_momentum;
            eprintln!(
                "{name}, J = {factor} I_b: ω1(10 s) {:.6} rad/s against the rigid {rigid:.6} ({:+.2e}); H1 {h1:.7e} against the impulse {impulse:.7e} ({:+.2e})",
                end.rotor_speed,
                end.rotor_speed / rigid - 1.0,
                h1 / impulse - 1.0
            );
            assert!((end.rotor_speed / rigid - 1.0).abs() < 0.03 / 1.6, "{name}, J = {factor} I_b: ω1 {} against {rigid}", end.rotor_speed);
            assert!((h1 / impulse - 1.0).abs() < 1e-2, "{name}, J = {factor} I_b: H1 {h1} against {impulse}");
            // The hub really takes its share: without it the same impulse would spin the blade (1 + J/I_b) times faster.
            let r0 = run(&base, 500, 0.02);
            let w0 = r0.last().unwrap().rotor_speed;
            assert!((w0 / end.rotor_speed / (1.0 + factor) - 1.0).abs() < 0.03 / 1.6, "J = 0 gives {w0}, J = {factor} I_b {}", end.rotor_speed);
        }
    }
}

#[test]
fn free_spin_with_a_hub_keeps_the_angular_momentum() {
    // 1.6 rad/s, no scene load, gravity along x̄1 (no moment about x̄1): the blade sags flapwise and
    // vibrates, its inertia about x̄1 changes and it trades angular momentum with the hub. The tolerance
    // is that of tests/solver/spin.rs (1e-4); the speed must change by much more than that for the test to
    // see the hub's share.
    for (name, base) in [("fixed-fixed 3+12", SceneConfig::default()), ("full FE", SceneConfig::full_fe())] {
        let ib = blade_inertia(&base);
        let cfg = SceneConfig { scene_load: false, rotor_speed0: 1.6, gravity: [9.81, 0.0, 0.0], hub_inertia: ib, ..base };
        let r = run(&cfg, 750, 0.02);
        let h0 = r[0].angular_momentum;
        assert!((h0 / ((ib + ib) * 1.6) - 1.0).abs() < 1e-9, "H1(0) {h0} against (I_b + J) Ω");
        let drift = r.iter().map(|o| (o.angular_momentum / h0 - 1.0).abs()).fold(0.0, f64::max);
        let speed = r.iter().map(|o| (o.rotor_speed / 1.6 - 1.0).abs()).fold(0.0, f64::max);
        eprintln!("{name}: over 15 s H1 moves by at most {drift:.2e}, the rotor speed by {speed:.2e}");
        assert!(drift < 1e-4, "{name}: H1 changed by {drift:.3e}");
        // A hub left out of the dynamics but counted in H1 would move H1 by about J/(I_b + J) = ½ of that.
        assert!(0.5 * speed > 5.0 * 1e-4, "{name}: the speed barely moved ({speed:.2e}), so the test cannot see the hub");
    }
}

#[test]
fn energy_balance_includes_the_hub() {
    // α = 0 (no numerical damping), the first 6 s of the Section 5 speed-up: E_kin + E_strain = W_ext.
    for (name, base) in [("fixed-fixed 3+12", SceneConfig::default()), ("full FE", SceneConfig::full_fe())] {
        let ib = blade_inertia(&base);
        let cfg = SceneConfig { alpha: 0.0, hub_inertia: ib, ..base };
        let r = run(&cfg, 300, 0.02);
        let scale = r.iter().map(|o| o.kinetic_energy + o.strain_energy).fold(0.0, f64::max);
        let worst = r.iter().map(|o| (o.kinetic_energy + o.strain_energy - o.external_work).abs()).fold(0.0, f64::max) / scale;
        let hub = 0.5 * ib * r.last().unwrap().rotor_speed.powi(2) / scale;
        eprintln!("{name}: |E_kin + E_strain - W_ext| at most {worst:.2e} of the largest energy (the hub's share {hub:.2})");
        assert!(worst < 1e-3, "{name}: energy balance off by {worst:.3e}");
        assert!(hub > 0.3, "the hub carries too little of the energy ({hub:.2}) for the test to see it");
    }
}

#[test]
fn hub_inertia_needs_the_hinge_and_a_finite_non_negative_value() {
    let bad = |cfg: SceneConfig, words: &[&str]| {
        let e = Scene::new(&cfg).err().unwrap_or_else(|| panic!("{cfg:?} was accepted")).to_string();
        for w in words {
            assert!(e.contains(w), "{w:?} not in {e:?}");
        }
    };
    bad(SceneConfig { hub_inertia: -1.0, ..SceneConfig::default() }, &["hub_inertia", ">= 0"]);
    bad(SceneConfig { hub_inertia: f64::NAN, ..SceneConfig::default() }, &["hub_inertia", "finite"]);
    bad(SceneConfig { hub_inertia: f64::INFINITY, ..SceneConfig::default() }, &["hub_inertia", "finite"]);
    for joint in [RootJoint::Clamped, RootJoint::PrescribedSpeed] {
        bad(SceneConfig { hub_inertia: 1e6, root_joint: joint, ..SceneConfig::default() }, &["hub_inertia", "root_joint = 1", "prescribed"]);
    }
    // Zero is the massless hub on every joint.
    for joint in [RootJoint::Hinge, RootJoint::Clamped, RootJoint::PrescribedSpeed] {
        Scene::new(&SceneConfig { hub_inertia: 0.0, root_joint: joint, ..SceneConfig::default() }).unwrap();
    }
}
