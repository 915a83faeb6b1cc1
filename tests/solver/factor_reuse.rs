//! Reuse of K̂'s factorization across steps (`dynamics::REFACTOR_CONTRACTION`, issues 2 and 4:
//! "a sparse or banded factorization, reused wherever the matrices allow"): it changes the solution
//! only within the Newton tolerance, it is actually reused, and a state carries the source of its
//! factorization, so that a rolled-back state continues bit for bit.

use flexblade::scene::{Inputs, Outputs, Scene, SceneConfig};

fn run(cfg: &SceneConfig, n: usize) -> (Vec<Outputs>, u64) {
    let mut s = Scene::new(cfg).unwrap();
    let out = steps(&mut s, cfg.dt, n);
    (out, s.system().factorizations)
}

/// The outputs after each of `n` steps of `dt` without inputs.
fn steps(s: &mut Scene, dt: f64, n: usize) -> Vec<Outputs> {
    (0..n)
        .map(|_| {
            s.advance(dt, &Inputs::default()).unwrap();
            s.outputs()
        })
        .collect()
}

fn max_abs(v: impl Iterator<Item = f64>) -> f64 {
    v.fold(0.0, |m, x| m.max(x.abs()))
}

/// Against the same scene refactorized at every step (the independent computation): tip x̄1 and root
/// F1 over 0-30 s agree to 5e-5 of their maximum. Newton itself converges to the same solution (the
/// residual is always exact), but the frames are updated after the first correction (paper Fig. 3)
/// and kept once every gap is below `frame_gap_tol` = 1e-6 of the substructure length: where in that
/// band a frame lands depends on the iterate at the update, and so on K̂. Measured: 8e-6 (full model;
/// updating the frames until the gaps are below 1e-9 L removes it, at 50 % more time). 5e-5 is 20x
/// below the fixed-fixed model's reduction error (about 1e-3) and the time-discretization error at
/// Δt = 0.02 s (docs/study).
#[test]
fn reuse_changes_the_solution_only_within_the_newton_tolerance() {
    for (name, cfg) in [("full FE", SceneConfig::full_fe()), ("fixed-fixed 3+12", SceneConfig::default())] {
        let (kept, n_kept) = run(&cfg, 1500);
        let (fresh, n_fresh) = run(&SceneConfig { reuse_factorization: false, ..cfg.clone() }, 1500);
        for (what, f) in [("tip x1", (|o: &Outputs| o.tip[0]) as fn(&Outputs) -> f64), ("root F1", |o: &Outputs| o.root_force[0])] {
            let scale = max_abs(fresh.iter().map(f));
            let dev = max_abs(kept.iter().zip(&fresh).map(|(a, b)| f(a) - f(b))) / scale;
            eprintln!("{name}: {what} deviation {dev:.2e} of max; factorizations {n_kept} kept, {n_fresh} fresh");
            assert!(dev <= 5e-5, "{name}: {what} deviates by {dev:.2e} of its maximum");
        }
        // Refactorized at every step, once per step at least; kept, on at most a tenth of the steps.
        assert!(n_fresh >= 1500, "{name}: {n_fresh} factorizations refactorizing every step");
        assert!(n_kept <= 150, "{name}: {n_kept} factorizations in 1500 steps with reuse");
    }
}

/// A state saved at 1 s continues from there exactly as it did the first time after the instance has
/// stepped on and factorized K̂ for another step length: the instance rebuilds the factorization the
/// state names (`State::k_source`).
#[test]
fn a_rolled_back_state_continues_bit_for_bit() {
    for cfg in [SceneConfig::full_fe(), SceneConfig::default()] {
        let mut s = Scene::new(&cfg).unwrap();
        for _ in 0..50 {
            s.advance(cfg.dt, &Inputs::default()).unwrap();
        }
        let saved = s.state_vector();
        let continue_run = |s: &mut Scene| steps(s, cfg.dt, 100);
        let first = continue_run(&mut s);
        let before = s.system().factorizations;
        s.advance(0.5 * cfg.dt, &Inputs::default()).unwrap();
        assert!(s.system().factorizations > before, "a new step length did not refactorize");
        s.set_state_vector(&saved).unwrap();
        let again = continue_run(&mut s);
        assert!(first == again, "the rolled-back run differs");
    }
}

/// The snapshot an FMU state keeps (`Scene::snapshot`, what the scene changes as it runs) rolls a
/// scene back bit for bit, as the state vector does, after the instance has stepped on at another
/// step length; it goes into a scene built anew with the same configuration as well (what
/// fmi2SetFMUstate does after fmi2Reset), and a scene of another shape refuses it, unchanged.
#[test]
fn a_snapshot_rolls_a_scene_back_bit_for_bit() {
    let cfg = SceneConfig::default();
    let mut s = Scene::new(&cfg).unwrap();
    for _ in 0..50 {
        s.advance(cfg.dt, &Inputs::default()).unwrap();
    }
    let snap = s.snapshot();
    let continue_run = |s: &mut Scene| steps(s, cfg.dt, 100);
    let first = continue_run(&mut s);
    s.advance(0.5 * cfg.dt, &Inputs::default()).unwrap();
    assert!(s.holds(&snap));
    s.restore(&snap).unwrap();
    assert!(continue_run(&mut s) == first, "the scene rolled back by its snapshot differs");
    let mut fresh = Scene::new(&cfg).unwrap();
    assert!(!fresh.holds(&snap), "a scene built anew is another build");
    fresh.restore(&snap).unwrap();
    assert!(continue_run(&mut fresh) == first, "a scene built anew and given the snapshot differs");
    let mut other = Scene::new(&SceneConfig::full_fe()).unwrap();
    let before = other.state_vector();
    assert!(other.restore(&snap).is_err(), "the full FE scene took the reduced scene's snapshot");
    assert!(other.state_vector() == before, "a refused snapshot changed the scene");
}
