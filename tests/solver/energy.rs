//! Free vibration of the clamped, non-rotating paper blade in its first mode (tip amplitude 0.1 m,
//! no load): energy conservation of the trapezoidal rule, the numerical damping that Newmark's
//! amplification matrix predicts, and the order of convergence in Δt.

use flexblade::newmark::Newmark;
use flexblade::scene::{Inputs, RootJoint, Scene, SceneConfig};

fn config(alpha: f64, dt: f64) -> SceneConfig {
    config_from(SceneConfig::full_fe(), alpha, dt)
}

/// The clamped, unloaded blade with `base`'s model, Newton tolerance 1e-10.
fn config_from(base: SceneConfig, alpha: f64, dt: f64) -> SceneConfig {
    SceneConfig { root_joint: RootJoint::Clamped, scene_load: false, alpha, dt, newton_tol: 1e-10, ..base }
}

/// A scene started in the first fixed-base mode with 0.1 m along x̄1 at the tip; returns it and ω1.
fn first_mode_scene(alpha: f64, dt: f64) -> (Scene, f64) {
    let mut scene = Scene::new(&config(alpha, dt)).unwrap();
    let w = scene.start_in_fixed_base_mode(0, 0.1).unwrap();
    (scene, w)
}

fn energy(s: &Scene) -> f64 {
    let o = s.outputs();
    o.kinetic_energy + o.strain_energy
}

/// Steps the free vibration to `t_end`: (final energy over the initial, largest relative change).
fn energy_history(s: &mut Scene, dt: f64, t_end: f64) -> (f64, f64) {
    let e0 = energy(s);
    let mut worst: f64 = 0.0;
    for _ in 0..(t_end / dt).round() as usize {
        s.advance(dt, &Inputs::default()).unwrap();
        worst = worst.max((energy(s) / e0 - 1.0).abs());
    }
    (energy(s) / e0, worst)
}

fn run_energy(alpha: f64, dt: f64, t_end: f64) -> (f64, f64, f64) {
    let (mut s, w) = first_mode_scene(alpha, dt);
    let (ratio, worst) = energy_history(&mut s, dt, t_end);
    (ratio, worst, w)
}

#[test]
fn trapezoidal_rule_conserves_the_energy() {
    // α = 0 is the trapezoidal rule, which conserves the energy of a linear system exactly; the frame
    // updates and the constraint linearization leave a small drift. The issue allows 0.5 % over 10 s.
    let (_, worst, w) = run_energy(0.0, 0.02, 10.0);
    assert!((w - 4.646).abs() < 0.01, "first non-rotating frequency {w}");
    assert!(worst < 0.005, "largest relative energy change {worst:e}");
}

#[test]
fn small_steps_keep_the_energy() {
    // The trapezoidal rule conserves the energy at any Δt; the frame updates every step must not feed
    // the steps' size back into it. At Δt = 1.25e-4 s, the convergence reference below, the largest
    // change over 2 s is 7.5e-7 (as at 0.02 s). When the joints opened by the re-expression were closed
    // through Newmark's velocity relation (γ/(βΔt) times the gap) it was 2.2e-3, and the frames started
    // unaligned (a first update of 4e-3 rad) it was 9e-4 after the first step.
    let (_, worst, _) = run_energy(0.0, 1.25e-4, 2.0);
    assert!(worst < 1e-5, "largest relative energy change {worst:e}");
}

#[test]
fn numerical_damping_matches_the_amplification_matrix() {
    // For α = 0.08 and Δt = 0.02 s the first mode decays per step by the spectral radius ρ of Newmark's
    // amplification matrix at ω1, so the energy after n steps is ρ^(2n) of the initial energy.
    let (dt, t_end) = (0.02, 10.0);
    let (ratio, _, w) = run_energy(0.08, dt, t_end);
    let rho = Newmark::new(0.08).spectral_radius(w, dt);
    let predicted = rho.powf(2.0 * t_end / dt);
    assert!((0.6..0.8).contains(&predicted), "prediction {predicted} (the issue expects about 0.71)");
    assert!((ratio - predicted).abs() < 0.1 * predicted, "energy ratio {ratio} against the predicted {predicted}");
}

/// Tip x̄1 at t = 2 s of the free vibration, frames updated every step.
fn tip_at_2s(alpha: f64, dt: f64) -> f64 {
    let (mut s, _) = first_mode_scene(alpha, dt);
    for _ in 0..(2.0 / dt).round() as usize {
        s.advance(dt, &Inputs::default()).unwrap();
    }
    assert!((s.time() - 2.0).abs() < 1e-9);
    s.outputs().tip[0]
}

#[test]
fn second_order_without_numerical_damping_against_a_moderate_reference() {
    // The trapezoidal rule is second-order accurate; the same against a coarser reference, Δt = 6.25e-4 s
    // (8e-8 m from the 1.25e-4 s one), over Δt = 0.02 ... 0.005 s.
    let p = observed_order_against(0.0, 6.25e-4, &[0.02, 0.01, 0.005]);
    assert!((1.8..=2.2).contains(&p), "observed order {p} for α = 0");
}

/// Least-squares slope of log(error) against log(Δt), against a run at Δt = 1.25e-4 s.
fn observed_order(alpha: f64) -> f64 {
    observed_order_against(alpha, 1.25e-4, &[0.02, 0.01, 0.005, 0.0025])
}

fn observed_order_against(alpha: f64, dt_ref: f64, dts: &[f64]) -> f64 {
    let reference = tip_at_2s(alpha, dt_ref);
    let pts: Vec<(f64, f64)> = dts.iter().map(|&dt| (f64::ln(dt), f64::ln((tip_at_2s(alpha, dt) - reference).abs()))).collect();
    eprintln!("α = {alpha}: reference {reference}; (ln Δt, ln error): {pts:?}");
    let n = pts.len() as f64;
    let (mx, my) = (pts.iter().map(|p| p.0).sum::<f64>() / n, pts.iter().map(|p| p.1).sum::<f64>() / n);
    pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum::<f64>() / pts.iter().map(|p| (p.0 - mx).powi(2)).sum::<f64>()
}

#[test]
fn second_order_without_numerical_damping() {
    // Measured 2.01 (errors 9.1e-5, 2.2e-5, 5.6e-6, 1.4e-6 m).
    let p = observed_order(0.0);
    assert!((1.8..=2.2).contains(&p), "observed order {p} for α = 0");
}

#[test]
fn first_order_with_numerical_damping() {
    // γ = ½ + α ≠ ½ makes Newmark first-order accurate.
    let p = observed_order(0.08);
    assert!((0.8..=1.2).contains(&p), "observed order {p} for α = 0.08");
}

/// Largest relative energy change over `t_end` of the first-mode free vibration at α = 0 with frames
/// updated only when their gap exceeds `tol`, for the full FE model or the default reduced one.
fn lazy_energy(reduced: bool, tol: f64, dt: f64, t_end: f64) -> f64 {
    let base = if reduced { SceneConfig::default() } else { SceneConfig::full_fe() };
    let cfg = SceneConfig { frame_update_tol: tol, ..config_from(base, 0.0, dt) };
    let mut s = Scene::new(&cfg).unwrap();
    s.start_in_fixed_base_mode(0, 0.1).unwrap();
    energy_history(&mut s, dt, t_end).1
}

#[test]
fn lazy_frame_updates_keep_the_energy_at_small_steps() {
    // Frames updated only past a 1 mm gap: their rates' correction was divided by one Δt however many
    // steps the frame had been predicted, which gained 190 % of the energy in 2 s at Δt = 2.5e-4 s.
    // Spread over the time since the last update, the full FE model keeps it within 2e-5 at every Δt
    // (measured 1.5e-6 to 3.7e-6; 7.5e-7 with updates every step).
    for dt in [5e-3, 1e-3, 2.5e-4] {
        let worst = lazy_energy(false, 1e-3, dt, 2.0);
        assert!(worst < 2e-5, "full FE model, dt {dt:e}: largest relative energy change {worst:e}");
    }
    // The reduced model too, from Δt = 0.02 s down (measured 8.2e-7 to 3.0e-6 with 1e-5 and 1 mm). It
    // drifted as Δt shrank (1.2e-4 at 1e-3 s, 1.5e-3 at 2.5e-4 s, so that Δt < 2e-3 s was refused)
    // while Newton accepted a step's first increment whatever its size: without frame updates after
    // it, no contraction was known and the stopping rule read θ = 0.
    for dt in [0.02, 5e-3, 1e-3, 2.5e-4] {
        for tol in [1e-5, 1e-3] {
            let worst = lazy_energy(true, tol, dt, 2.0);
            assert!(worst < 2e-5, "reduced model, dt {dt:e}, frame_update_tol {tol:e}: largest relative energy change {worst:e}");
        }
    }
}

/// Issue 18's moderate-amplitude free vibration (the paper's blade clamped, a 1e4 N tip force for the
/// first 0.2 s, then free, tip 0.39 m; Δt = 5e-3 s) with the frames held where they start: the linear
/// substructures in fixed frames under the trapezoidal rule conserve E_kin + E_strain − W_ext over
/// 2-10 s to round-off (measured 6e-15 fixed-fixed, 7e-13 full FE; within 1e-10 asked), so the drift
/// with the frames updated every step (2.5e-4 and 3.6e-4, the issue asks 1e-4; docs/method.md) is
/// the frames' motion, not the integrator's or the substructures' own.
#[test]
fn held_frames_keep_the_moderate_free_vibration_energy_to_round_off() {
    for base in [SceneConfig::default(), SceneConfig::full_fe()] {
        let cfg = SceneConfig { root_joint: RootJoint::Clamped, scene_load: false, damping_ratio: 0.0, alpha: 0.0, dt: 0.005, update_frames: false, ..base };
        let mut s = Scene::new(&cfg).unwrap();
        let (mut lo, mut hi, mut e) = (f64::INFINITY, f64::NEG_INFINITY, 0.0);
        for k in 1..=500 {
            let t = k as f64 * 0.02;
            s.advance(0.02, &Inputs { f_ext: if t <= 0.2 + 1e-9 { [1e4, 0.0, 0.0] } else { [0.0; 3] }, ..Inputs::default() }).unwrap();
            let o = s.outputs();
            if t >= 2.0 {
                let b = o.kinetic_energy + o.strain_energy - o.external_work;
                (lo, hi, e) = (lo.min(b), hi.max(b), o.kinetic_energy + o.strain_energy);
            }
        }
        assert!((hi - lo) / e < 1e-10, "{:?}: energy drift {:.3e} with the frames held", cfg.reduction, (hi - lo) / e);
    }
}

/// The power that the semi-discrete model's own non-conservative terms put into the moderate free
/// vibration (the geometric stiffness off), W: (1) the linear substructure in a turning frame: its
/// elastic forces K u, fixed to the frame, do work on the frame's turning of the deformation,
/// −Σ (K u)ᵀ P (ω × u) over the nodes' translations (P the coordinates' projection, the identity for
/// an FE body); with the frame following a body that moves as a rigid body this is zero only to
/// first order in u; (2) the joints' rotation rows put their multipliers on the nodes' spins, not
/// on the rows' gradients with respect to φ (`RowEval::forces`, chosen so that the angular momentum
/// is kept), and do the work λ (forces − grads)·(u̇, φ̇) on the motion that the rows allow.
fn model_power(s: &Scene) -> f64 {
    use nalgebra::Vector3;
    let (st, m) = (s.state(), &s.system().model);
    let mut p = 0.0;
    for (k, b) in m.bodies.iter().enumerate() {
        let (omega, z) = (st.frames[k].omega, m.body_slice(k, &st.z));
        let y = b.to_fe(z);
        let mut turned = vec![0.0; y.len()];
        for j in 0..y.len() / 6 {
            let u = Vector3::new(y[6 * j], y[6 * j + 1], y[6 * j + 2]);
            turned[6 * j..6 * j + 3].copy_from_slice(omega.cross(&u).as_slice());
        }
        let mut pt = vec![0.0; z.len()];
        b.from_fe(&turned, &mut pt);
        p -= b.ke.quad(&pt, z);
    }
    let hub = st.hub_pose();
    for i in 0..m.n_constraints() {
        let e = m.eval_row(i, &st.frames, &st.z, &hub);
        for (slot, (end, grad)) in e.grads.iter().enumerate() {
            let Some(end) = *end else { continue };
            let rates = m.body_slice(end.body, &st.zd);
            p -= st.lam[i] * (0..6).map(|r| (e.forces[slot][r] - grad[r]) * m.observer(end).value(r, rates)).sum::<f64>();
        }
    }
    p
}

/// Issue 18's moderate free vibration at α = 0 without the geometric stiffness, full FE model:
/// (largest change over 2-6 s of E_kin + E_strain − W_ext, the same less the work of `model_power`),
/// both over the energy.
fn moderate_balance(substructures: usize, elements: usize, dt: f64) -> (f64, f64) {
    let base = SceneConfig::full_fe();
    let cfg = SceneConfig { root_joint: RootJoint::Clamped, scene_load: false, damping_ratio: 0.0, alpha: 0.0, dt, substructures, elements, geometric_stiffness: false, ..base };
    let mut s = Scene::new(&cfg).unwrap();
    let (mut raw, mut closed) = ((f64::INFINITY, f64::NEG_INFINITY), (f64::INFINITY, f64::NEG_INFINITY));
    let (mut work, mut p0, mut e) = (0.0, model_power(&s), 0.0);
    for k in 1..=(6.0 / dt).round() as usize {
        let t = k as f64 * dt;
        s.advance(dt, &Inputs { f_ext: if t <= 0.2 + 1e-9 { [1e4, 0.0, 0.0] } else { [0.0; 3] }, ..Inputs::default() }).unwrap();
        let p1 = model_power(&s);
        work += 0.5 * (p0 + p1) * dt;
        p0 = p1;
        let o = s.outputs();
        if t >= 2.0 {
            let b = o.kinetic_energy + o.strain_energy - o.external_work;
            raw = (raw.0.min(b), raw.1.max(b));
            closed = (closed.0.min(b - work), closed.1.max(b - work));
            e = o.kinetic_energy + o.strain_energy;
        }
    }
    ((raw.1 - raw.0) / e, (closed.1 - closed.0) / e)
}

/// The α = 0 energy drift of the moderate free vibration with the frames moving (2.5e-4 fixed-fixed,
/// 3.6e-4 full FE on 2 × 10 elements at Δt = 5e-3 s; issue 18 asks 1e-4) is the model's, not the
/// integrator's: with the work of the two terms of `model_power` taken out, the balance closes to a
/// fraction of it for one, two and four substructures. Measured at Δt = 2.5e-3 s over 2-6 s:
/// raw 2.3e-3, 2.2e-4, 3.7e-4 (1 × 20, 2 × 10, 4 × 5; the turning frame dominates one long
/// substructure, the joints many short ones), closed 9.6e-5, 1.0e-5, 1.5e-5. Asked: closed within
/// 1.5e-4 and within a fifth of the raw drift.
#[test]
fn the_free_vibration_energy_drift_is_the_work_of_the_frames_and_the_joints() {
    for (ns, ne) in [(1, 20), (2, 10), (4, 5)] {
        let (raw, closed) = moderate_balance(ns, ne, 2.5e-3);
        assert!(closed < 1.5e-4 && closed < 0.2 * raw, "{ns} x {ne} substructures: drift {raw:.3e}, {closed:.3e} with the model's own work out");
    }
}
