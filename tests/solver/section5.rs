//! The paper's Section 5 scene with the full FE model (132 DOF, 11 constraints, α = 0.08, Δt = 0.02 s):
//! checks against the paper's statements and against conservation of angular momentum.

use flexblade::scene::{Inputs, Outputs, Scene, SceneConfig};
use std::sync::OnceLock;

fn run() -> &'static Vec<Outputs> {
    static RUN: OnceLock<Vec<Outputs>> = OnceLock::new();
    RUN.get_or_init(|| {
        let cfg = SceneConfig::full_fe();
        let mut scene = Scene::new(&cfg).expect("Section 5 scene");
        assert_eq!(scene.n_dof(), 132);
        let mut out = vec![scene.outputs()];
        for _ in 0..1500 {
            scene.advance(0.02, &Inputs::default()).unwrap_or_else(|e| panic!("the Section 5 run failed: {e}"));
            out.push(scene.outputs());
        }
        out
    })
}

fn at(t: f64) -> &'static Outputs {
    run().iter().min_by(|a, b| (a.time - t).abs().total_cmp(&(b.time - t).abs())).unwrap()
}

#[test]
fn runs_to_30_s_on_the_paper_mesh() {
    let r = run();
    assert_eq!(r.len(), 1501);
    assert!((r.last().unwrap().time - 30.0).abs() < 1e-9);
    assert_eq!(r[0].frames.len(), 2);
}

#[test]
fn rotor_reaches_the_nominal_speed_at_10_s() {
    // A rigid blade with I = 3.185e6 kg m² reaches 5.096e6 / 3.185e6 = 1.600 rad/s; the flexible one
    // lags slightly (its tip is loaded edgewise). The issue asks [1.57, 1.63].
    let o = at(10.0);
    for f in &o.frames {
        assert!((1.57..=1.63).contains(&f.omega[0]), "ω1 at 10 s = {}", f.omega[0]);
    }
    assert!((1.57..=1.63).contains(&o.rotor_speed), "rotor speed {}", o.rotor_speed);
}

#[test]
fn angular_momentum_equals_the_applied_angular_impulse() {
    // Conservation law: with the hinge free about x̄1 and no other load, H1(10 s) equals the angular
    // impulse of the Eq. 55 load. Nominal: 29.12 m · ½ · 3.5e4 N · 10 s = 5.096e6 N m s (the lever arm
    // taken as the undeformed radius). Actual: ∫ (x̄_load × F̄) · ē1 dt over the run (trapezoid).
    let r = run();
    let h1 = at(10.0).angular_momentum;
    let nominal = 29.12 * 0.5 * 3.5e4 * 10.0;
    assert!((h1 - nominal).abs() < 0.01 * nominal, "H1 = {h1}, nominal {nominal}");
    let moment = |o: &Outputs| o.load_point[1] * o.load_force[2] - o.load_point[2] * o.load_force[1];
    let mut impulse = 0.0;
    for w in r.windows(2) {
        if w[1].time <= 10.0 + 1e-9 {
            impulse += 0.5 * (moment(&w[0]) + moment(&w[1])) * (w[1].time - w[0].time);
        }
    }
    assert!((h1 - impulse).abs() < 0.01 * impulse.abs(), "H1 = {h1}, ∫ moment dt = {impulse}");
}

#[test]
fn root_force_follows_the_flap_load() {
    // Paper, Section 5.2 and Fig. 9a: the reaction is ≈ P1 at t = 20 s and its mean for t > 20 s is
    // ≈ 1.35e5 N = P1 (1 − p) (the mean of the Eq. 55 load).
    let p1 = 1.5e5;
    let f20 = at(20.0).root_force[0];
    assert!((f20 - p1).abs() < 0.1 * p1, "F1(20 s) = {f20}");
    let late: Vec<f64> = run().iter().filter(|o| o.time > 20.0 + 1e-9).map(|o| o.root_force[0]).collect();
    let mean = late.iter().sum::<f64>() / late.len() as f64;
    let want = p1 * (1.0 - 0.1);
    assert!((mean - want).abs() < 0.03 * want, "mean F1 over 20 < t <= 30 = {mean}");
}

#[test]
fn constraints_hold_at_every_step() {
    let worst = run().iter().map(|o| o.constraint_residual).fold(0.0, f64::max);
    assert!(worst < 1e-8 * 44.8, "largest constraint residual {worst} m");
}

#[test]
fn outputs_are_finite() {
    for o in run() {
        assert!(o.tip.iter().chain(&o.root_force).chain(&o.root_moment).all(|v| v.is_finite()), "t = {}", o.time);
        assert!(o.kinetic_energy.is_finite() && o.strain_energy.is_finite());
    }
}

/// Tip x̄1 of the full FE scene over 30 s at step dt (one value per step, with the step times).
fn tip_x1_run(dt: f64) -> (Vec<f64>, Vec<f64>) {
    let cfg = SceneConfig { dt, ..SceneConfig::full_fe() };
    let mut s = Scene::new(&cfg).unwrap();
    let n = (30.0 / dt).round() as usize;
    let (mut t, mut x) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for _ in 0..n {
        s.advance(dt, &Inputs::default()).unwrap_or_else(|e| panic!("dt = {dt}: {e}"));
        let o = s.outputs();
        t.push(o.time);
        x.push(o.tip[0]);
    }
    (t, x)
}

#[test]
fn small_steps_converge_over_the_whole_scene() {
    // Issue 5's reference criterion: halving Δt from 2.5 ms changes the RMS of tip x̄1 over 10-30 s by
    // less than 0.1 %. (A frame-update change once made the 2.5 ms run diverge at 17 s, which only the
    // study's reference run showed.)
    let rms = |(t, x): &(Vec<f64>, Vec<f64>)| {
        let v: Vec<f64> = t.iter().zip(x).filter(|(t, _)| **t > 10.0 - 1e-9).map(|(_, x)| *x).collect();
        (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt()
    };
    let (a, b) = (rms(&tip_x1_run(2.5e-3)), rms(&tip_x1_run(1.25e-3)));
    assert!(((a - b) / b).abs() < 1e-3, "RMS of tip x1 over 10-30 s: {a} at 2.5 ms, {b} at 1.25 ms");
}
