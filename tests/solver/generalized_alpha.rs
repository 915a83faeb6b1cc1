//! Generalized-α (`integrator` 1, Arnold & Brüls 2007) against Newmark and against its own analysis:
//! the trapezoidal limit, the order of convergence of motion and root loads, and the numerical damping
//! of the first flap mode against the amplification matrix.

use flexblade::newmark::Newmark;
use flexblade::scene::{Inputs, Integrator, RootJoint, Scene, SceneConfig};

fn ga(rho_inf: f64) -> SceneConfig {
    SceneConfig { integrator: Integrator::GeneralizedAlpha, rho_inf, ..SceneConfig::default() }
}

/// The Section 5 speed-up to t = 8 s at step `dt`, sampled every 0.04 s: tip position and velocity
/// (fixed frame) and root force.
fn speed_up(cfg: &SceneConfig, dt: f64) -> Vec<([f64; 3], [f64; 3], [f64; 3])> {
    let mut s = Scene::new(&SceneConfig { dt, newton_tol: 1e-12, ..cfg.clone() }).unwrap();
    let mut out = Vec::new();
    for _ in 0..200 {
        s.advance(0.04, &Inputs::default()).unwrap();
        let o = s.loads_and_motion();
        let sys = s.system();
        let (k, st) = (sys.model.bodies.len() - 1, s.state());
        let b = &sys.model.bodies[k];
        let m = sys.motion(k, &b.node_b, b.length, st);
        let (_, v, _) = st.frames[k].point_kinematics(&m);
        out.push((o.tip, v.into(), o.root_force));
    }
    out
}

/// RMS over the samples after t = 0.1 s of the distance to the reference: (tip, velocity, root force).
fn rms_error(x: &[([f64; 3], [f64; 3], [f64; 3])], r: &[([f64; 3], [f64; 3], [f64; 3])]) -> (f64, f64, f64) {
    let n = x.len() - 2;
    let ms = |f: &dyn Fn(&([f64; 3], [f64; 3], [f64; 3]), &([f64; 3], [f64; 3], [f64; 3])) -> f64| (x[2..].iter().zip(&r[2..]).map(|(a, b)| f(a, b).powi(2)).sum::<f64>() / n as f64).sqrt();
    (ms(&|a, b| dist(&a.0, &b.0)), ms(&|a, b| dist(&a.1, &b.1)), ms(&|a, b| dist(&a.2, &b.2)))
}

fn dist(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// ρ∞ = 1 (α_m = α_f = ½) started from a_0 = q̈_0 is the trapezoidal rule: the loaded Section 5 scene
/// follows Newmark at α = 0 to round-off over its first 10 s (measured 4e-12 m of tip x̄1; the two
/// differ only in the order of the floating-point operations).
#[test]
fn rho_one_is_the_trapezoidal_rule() {
    let run = |cfg: SceneConfig| {
        let mut s = Scene::new(&cfg).unwrap();
        (0..500).map(|_| {
            s.advance(0.02, &Inputs::default()).unwrap();
            s.loads_and_motion().tip
        }).collect::<Vec<_>>()
    };
    let (a, b) = (run(SceneConfig { alpha: 0.0, ..SceneConfig::default() }), run(ga(1.0)));
    let worst = a.iter().zip(&b).map(|(x, y)| dist(x, y)).fold(0.0, f64::max);
    assert!(worst < 1e-9, "generalized-α at ρ∞ = 1 departs from the trapezoidal rule by {worst:.3e} m");
}

/// Order of convergence in Δt on the Section 5 speed-up (8 s, the 33-DOF model, sampled every
/// 0.04 s), the RMS of the errors after the first 0.1 s against Δt = 6.25e-4 s, from Δt = 0.04, 0.02
/// and 0.01 s; started from consistent accelerations and multipliers and a_0 = q̈_0 (Arnold & Brüls
/// 2007, Sec. 4). Measured orders (0.04 → 0.02, 0.02 → 0.01):
///   ρ∞ = 0: tip 2.00, 2.00; velocity 2.01, 2.00; root force 2.00, 1.94
///   ρ∞ = 0.5: 2.00, 2.00; 2.00, 1.98; 1.93, 1.47
///   ρ∞ = 0.8: 2.00, 2.00; 1.99, 1.95; 1.85, 1.10
///   ρ∞ = 0.9: 2.00, 2.00; 1.99, 1.94; 1.83, 1.05
///   ρ∞ = 1: 2.00, 2.00; 1.99, 1.94; 1.82, 1.04, from the consistent multipliers that the outputs of
///   the trapezoidal rule read (its raw ones do not converge: 2.4e5 N RMS at every Δt, the undamped
///   multiplier error of Cardona & Géradin 1989, `tests/solver/root_loads.rs`).
/// At the finer steps the root force converges at about 1.6 (successive differences from 5e-3 to
/// 1.6e-4 s at ρ∞ = 0.5: ratios 2.9, 3.3, 2.2, 3.2), below the second order of the analysis; the
/// tip's position stays at 2. Newmark at α = 0.08 is first order.
#[test]
fn generalized_alpha_converges_at_second_order() {
    let orders = |cfg: &SceneConfig| {
        let runs: Vec<_> = [0.04, 0.02, 0.01, 6.25e-4].iter().map(|&dt| speed_up(cfg, dt)).collect();
        let e: Vec<_> = runs[..3].iter().map(|x| rms_error(x, &runs[3])).collect();
        let o = |a: f64, b: f64| (a / b).log2();
        (e.clone(), [0, 1].map(|k| [o(e[k].0, e[k + 1].0), o(e[k].1, e[k + 1].1), o(e[k].2, e[k + 1].2)]))
    };
    for rho in [0.0, 0.5, 0.8, 0.9, 1.0] {
        let (e, [coarse, fine]) = orders(&ga(rho));
        eprintln!("ρ∞ = {rho}: orders (tip, velocity, root force) {coarse:.2?} then {fine:.2?}; errors {e:.3?}");
        assert!(coarse[0] >= 1.9 && fine[0] >= 1.9, "ρ∞ = {rho}: tip orders {coarse:?} {fine:?}");
        assert!(coarse[1] >= 1.9 && fine[1] >= 1.85, "ρ∞ = {rho}: velocity orders {coarse:?} {fine:?}");
        // ρ∞ = 1 is the trapezoidal rule, whose output root loads are its consistent multipliers
        // (`tests/solver/root_loads.rs`; its raw ones do not converge).
        assert!(coarse[2] >= 1.8, "ρ∞ = {rho}: root force order {:.2}", coarse[2]);
    }
    let (_, [coarse, _]) = orders(&SceneConfig::default());
    assert!((0.8..1.3).contains(&coarse[0]), "Newmark α = 0.08: tip order {:.2}, expected 1", coarse[0]);
}

/// The numerical damping of the first flap mode at Δt = 0.02 s: the clamped paper blade started in
/// its first fixed-base mode (tip 5 cm, linear), free decay over 30 s; the damping ratio from the
/// decay of the tip's peaks against the amplification matrix's (`Newmark::numerical_damping` at the
/// mode's frequency), within 5 % (plus 2e-5 for the small ones). Side by side, the paper's α = 0.08
/// and generalized-α at the same ρ∞ (1 − α)/(1 + α) = 0.852: at ω Δt = 0.093 the first damps the
/// mode by ξ = 3.7e-3, the second by 2e-7 (ρ∞ = 0.5: 1.5e-5; ρ∞ = 0: 3.9e-4), measured and from the
/// amplification matrix alike.
#[test]
fn flap_mode_decay_matches_the_amplification_matrix() {
    let dt = 0.02;
    for (name, cfg, nm) in [
        ("Newmark α = 0.08", SceneConfig::default(), Newmark::new(0.08)),
        ("generalized-α ρ∞ = 0.852", ga(0.852), Newmark::generalized_alpha(0.852)),
        ("generalized-α ρ∞ = 0.5", ga(0.5), Newmark::generalized_alpha(0.5)),
        ("generalized-α ρ∞ = 0", ga(0.0), Newmark::generalized_alpha(0.0)),
    ] {
        let cfg = SceneConfig { root_joint: RootJoint::Clamped, scene_load: false, dt, ..cfg };
        let mut s = Scene::new(&cfg).unwrap();
        let omega = s.start_in_fixed_base_mode(0, 0.05).unwrap();
        let mut tip = vec![s.loads_and_motion().tip[0]];
        for _ in 0..1500 {
            s.advance(dt, &Inputs::default()).unwrap();
            tip.push(s.loads_and_motion().tip[0]);
        }
        // Peaks of the tip's x̄1 about its mean (parabolic interpolation), first and last.
        let mean = tip.iter().sum::<f64>() / tip.len() as f64;
        let peaks: Vec<(f64, f64)> = (1..tip.len() - 1)
            .filter(|&i| tip[i] - mean > tip[i - 1] - mean && tip[i] >= tip[i + 1])
            .map(|i| {
                let (a, b, c) = (tip[i - 1] - mean, tip[i] - mean, tip[i + 1] - mean);
                let d = 0.5 * (a - c) / (a - 2.0 * b + c);
                ((i as f64 + d) * dt, b - 0.25 * (a - c) * d)
            })
            .collect();
        let (first, last) = (peaks[1], peaks[peaks.len() - 1]);
        let cycles = (peaks.len() - 2) as f64;
        let measured = (first.1 / last.1).ln() / (2.0 * std::f64::consts::PI * cycles);
        let (want, _) = nm.numerical_damping(omega, dt);
        eprintln!("{name}: ω1 = {omega:.4} rad/s, ω Δt = {:.3}; damping ratio {measured:.3e} from {cycles} cycles, amplification matrix {want:.3e}", omega * dt);
        assert!((measured - want).abs() <= 0.05 * want + 2e-5, "{name}: measured ξ = {measured:.3e}, the amplification matrix gives {want:.3e}");
    }
}
