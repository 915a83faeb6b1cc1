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
