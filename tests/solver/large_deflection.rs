//! Large static deflection of a clamped cantilever under a tip force of fixed direction, up to
//! P L² / E I = 3, through the full dynamic solver (moving frames updated every step, Newmark with
//! heavy stiffness-proportional damping and a slow load ramp), against the elastica.
//!
//! Reference: the inextensible elastica, E I θ'' = −P cos θ, θ(0) = 0, θ'(L) = 0, with the tip at
//! x = ∫ sin θ ds (along the load) and z = ∫ cos θ ds (along the undeformed axis), solved here by
//! shooting on θ'(0) (RK4, 4000 steps, bisection). Cross-check: Bisshopp & Drucker, "Large deflection
//! of cantilever beams", Q. Appl. Math. 3 (1945) 272-275, tabulate for P L² / E I = 3 a tip deflection
//! of 0.60325 L along the load (quoted here from the table as it is commonly reproduced; the shooting
//! below gives 0.603253, an independent confirmation of both).
//!
//! Each substructure is a linear FE body in its own moving frame (Section 2), so the geometric
//! nonlinearity is carried by the frames alone: the answer must approach the elastica as substructures
//! are added (1, 2, 4, 8 with 16 elements in total). Within a substructure the linear FE model is
//! nodally exact for end loads, so the number of elements per substructure does not matter (measured:
//! 64 elements in total give the same tips to 6 digits); only the number of frames does. With 16 and
//! 32 substructures the error levels off near 1.5e-4 L, where the beam's axial stretch (which the
//! inextensible elastica lacks) takes over.

use flexblade::beam::UniformBlade;
use flexblade::scene::{BladeSource, Inputs, RootJoint, Scene, SceneConfig};
use std::time::Instant;

/// Load parameter P L² / E I.
const LOAD: f64 = 3.0;
const ELEMENTS_TOTAL: usize = 16;
/// Ramp over about 6 periods of the first mode, then hold for 12 decay times 1/(ζ ω1). The static
/// answer does not depend on the path: dt = 0.02 s with a 2 s ramp gives the same tips to 6 digits.
const T_RAMP: f64 = 3.0;
const T_HOLD: f64 = 2.0;
const DT: f64 = 0.01;

/// A 10 m beam, E I2' = 1.2e7 N m² (flapwise, resisting u1 and so the load along x̄1),
/// μ = 100 kg/m: first flap frequency 12.18 rad/s (1.94 Hz, period 0.52 s). E I1' = 4 E I2' keeps
/// the edgewise modes out of the way. Axial strain at full load P / E A = 2.4e-4, so the beam is
/// inextensible to that order, as the elastica assumes.
fn beam() -> UniformBlade {
    UniformBlade { length: 10.0, area: 0.05, i1: 1.6e-3, i2: 4e-4, k: 1e-3, twist: 0.0, e: 3e10, g: 3e10 / 2.6, rho: 2000.0 }
}

/// The elastica for a tip load parameter `alpha` = P L² / E I on a unit length: (x_tip, z_tip).
fn elastica(alpha: f64) -> (f64, f64) {
    let n = 4000;
    let h = 1.0 / n as f64;
    // State (θ, θ', x, z); θ'' = −α cos θ, x' = sin θ, z' = cos θ.
    let f = |s: [f64; 4]| [s[1], -alpha * s[0].cos(), s[0].sin(), s[0].cos()];
    let shoot = |c: f64| {
        let mut s = [0.0, c, 0.0, 0.0];
        for _ in 0..n {
            let k1 = f(s);
            let k2 = f(std::array::from_fn(|i| s[i] + 0.5 * h * k1[i]));
            let k3 = f(std::array::from_fn(|i| s[i] + 0.5 * h * k2[i]));
            let k4 = f(std::array::from_fn(|i| s[i] + h * k3[i]));
            s = std::array::from_fn(|i| s[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        }
        s
    };
    // θ'(0) = α z_tip lies in (0, α]; θ'(1) is negative at c = 0⁺ and ≥ 0 at c = α.
    let (mut a, mut b) = (1e-9, alpha);
    assert!(shoot(a)[1] < 0.0 && shoot(b)[1] > 0.0, "elastica: the shooting bracket does not hold a root");
    for _ in 0..80 {
        let m = 0.5 * (a + b);
        if shoot(m)[1] < 0.0 { a = m } else { b = m }
    }
    let s = shoot(0.5 * (a + b));
    // Consistency: the root moment θ'(0) = α z_tip (moment equilibrium of the whole beam).
    assert!((0.5 * (a + b) - alpha * s[3]).abs() < 1e-9, "elastica: θ'(0) = {} but α z_tip = {}", 0.5 * (a + b), alpha * s[3]);
    (s[2], s[3])
}

struct Run {
    x: f64,
    z: f64,
    /// Largest change of the tip over the last 0.5 s, m (how static the end state is).
    drift: f64,
    seconds: f64,
    max_iterations: usize,
}

/// Ramp the tip force along x̄1 to P = LOAD · E I / L² over `T_RAMP` with a half-cosine, hold it,
/// and return the final tip position.
fn run(substructures: usize) -> Run {
    let u = beam();
    let (l, ei) = (u.length, u.e * u.i2);
    let p = LOAD * ei / (l * l);
    let omega1 = 1.875_104_07f64.powi(2) / (l * l) * (ei / (u.rho * u.area)).sqrt();
    let cfg = SceneConfig {
        blade: BladeSource::Uniform(u),
        root_joint: RootJoint::Clamped,
        substructures,
        elements: ELEMENTS_TOTAL / substructures,
        dt: DT,
        // ζ = 0.5 at the first flap frequency (the decay time 1/(ζ ω1) = 0.16 s); the higher modes
        // are overdamped.
        damping_ratio: 0.5,
        damping_omega: omega1,
        scene_load: false,
        load_radius: l,
        update_frames: true,
        ..SceneConfig::full_fe()
    };
    let mut scene = Scene::new(&cfg).unwrap();
    let start = Instant::now();
    let steps = ((T_RAMP + T_HOLD) / DT).round() as usize;
    let mut max_iterations = 0;
    let mut history = Vec::with_capacity(steps);
    for k in 1..=steps {
        let t = k as f64 * DT;
        let ramp = if t < T_RAMP { 0.5 * (1.0 - (std::f64::consts::PI * t / T_RAMP).cos()) } else { 1.0 };
        let inputs = Inputs { f_ext: [p * ramp, 0.0, 0.0], ..Inputs::default() };
        scene.advance(DT, &inputs).unwrap_or_else(|e| panic!("{substructures} substructures: step to t = {t}: {e}"));
        let o = scene.outputs();
        max_iterations = max_iterations.max(o.newton_iterations);
        history.push(o.tip);
    }
    let last = *history.last().unwrap();
    let window = (0.5 / DT).round() as usize;
    let drift = history[steps - window..].iter().map(|t| ((t[0] - last[0]).powi(2) + (t[2] - last[2]).powi(2)).sqrt()).fold(0.0, f64::max);
    Run { x: last[0] / l, z: last[2] / l, drift, seconds: start.elapsed().as_secs_f64(), max_iterations }
}

#[test]
fn elastica_reproduces_bisshopp_and_drucker() {
    let (x, z) = elastica(LOAD);
    eprintln!("elastica, P L²/E I = {LOAD}: x_tip/L = {x:.6}, z_tip/L = {z:.6} (Bisshopp & Drucker: 0.60325)");
    // 1e-4: the tabulated value has 5 digits.
    assert!((x - 0.60325).abs() < 1e-4, "elastica x_tip/L = {x} against Bisshopp & Drucker 0.60325");
    // Small loads: the linear answer P L³ / 3 E I, i.e. x = α / 3.
    let (x, _) = elastica(1e-4);
    assert!((x - 1e-4 / 3.0).abs() < 1e-4 * 1e-4, "elastica at a small load: {x}");
}

#[test]
fn large_tip_deflection_converges_to_the_elastica_with_substructures() {
    let (xe, ze) = elastica(LOAD);
    eprintln!("P L²/E I = {LOAD}; elastica tip x/L = {xe:.6}, z/L = {ze:.6}");
    eprintln!("{:>4} {:>5} {:>10} {:>10} {:>10} {:>10} {:>9} {:>6} {:>7}", "subs", "elems", "x/L", "z/L", "err x/L", "err z/L", "drift m", "iters", "wall s");
    let mut errors = Vec::new();
    for nb in [1usize, 2, 4, 8] {
        let r = run(nb);
        let (ex, ez) = (r.x - xe, r.z - ze);
        let err = (ex * ex + ez * ez).sqrt();
        eprintln!("{nb:>4} {:>5} {:>10.6} {:>10.6} {ex:>+10.2e} {ez:>+10.2e} {:>9.1e} {:>6} {:>7.2}", ELEMENTS_TOTAL / nb, r.x, r.z, r.drift, r.max_iterations, r.seconds);
        // The end state must be static, far below the differences being measured.
        assert!(r.drift < 1e-5 * beam().length, "{nb} substructures: the tip still moves by {} m over the last 0.5 s", r.drift);
        errors.push(err);
    }
    for w in errors.windows(2) {
        assert!(w[1] < w[0], "the error to the elastica does not decrease with substructures: {errors:?}");
        // Each doubling of the substructures cuts the error about 4 times (measured 4.5, 4.3, 3.7:
        // the chord frames leave an O((L / n)²) error); 3 leaves room but fails a method that stalls.
        assert!(w[0] / w[1] > 3.0, "the error to the elastica falls too slowly with substructures: {errors:?}");
    }
    // Bound on the 8-substructure error |Δ tip| / L. Measured (release, dt = 0.01 s): 9.9e-4
    // (x +9.2e-4, z +3.8e-4), consistent with the O((L / n)²) trend (3.7e-3 / 4 = 9e-4 from 4
    // substructures). The model's own floor is far lower: axial stretch P / E A = 2.4e-4 moves the tip
    // by at most ~1e-4 L, the end state drifts by < 1e-7 L, and the elastica is exact to ~1e-9.
    // 1.5e-3 L leaves 50% over the measurement.
    assert!(errors[3] < 1.5e-3, "8 substructures: tip error {} L exceeds 1.5e-3 L", errors[3]);
}

/// Issue 18's scene: a uniform 10 m blade (μ = 100 kg/m, E I flap 1e6 N m², edge 1e7, G J 1e6)
/// clamped, a dead tip force along x̄1 ramped linearly over 30 s to P L²/E I = `load`, then held to
/// 40 s; stiffness-proportional damping ζ = 0.2 at 5.15 rad/s, Δt = 0.02 s. A 1 mN edgewise force
/// breaks the symmetry that otherwise keeps every edgewise and torsional coordinate of the FE model
/// at exactly zero (round-off in a reduced basis does not), so that an instability in those
/// directions cannot hide. Returns the tip history (every 0.5 s) and the most Newton iterations of a
/// step, or the error of the step that failed.
fn ramp_run(load: f64, substructures: usize, elements: usize, reduction: flexblade::scene::Reduction) -> Result<(Vec<[f64; 3]>, usize), String> {
    let u = UniformBlade { length: 10.0, area: 0.1, i1: 1e-3, i2: 1e-4, k: 1e6 / (1e10 / 2.6), twist: 0.0, e: 1e10, g: 1e10 / 2.6, rho: 1000.0 };
    let cfg = SceneConfig {
        blade: BladeSource::Uniform(u),
        root_joint: RootJoint::Clamped,
        substructures,
        elements,
        dt: 0.02,
        damping_ratio: 0.2,
        scene_load: false,
        load_radius: 10.0,
        reduction,
        ..SceneConfig::default()
    };
    let mut scene = Scene::new(&cfg).map_err(|e| e.to_string())?;
    let p = load * 1e6 / 100.0;
    let (mut tips, mut iterations) = (Vec::new(), 0);
    for k in 1..=2000 {
        let t = k as f64 * 0.02;
        let inputs = Inputs { f_ext: [p * (t / 30.0).min(1.0), 1e-3, 0.0], ..Inputs::default() };
        scene.advance(0.02, &inputs).map_err(|e| e.to_string())?;
        let o = scene.loads_and_motion();
        iterations = iterations.max(o.newton_iterations);
        if k % 25 == 0 {
            tips.push(o.tip);
        }
    }
    Ok((tips, iterations))
}

/// The default reduced model (Craig-Bampton fixed-fixed) follows the full FE model on the same
/// substructures under large deflection, for P L²/E I = 1 and 3 on 2 × 10, 4 × 5 and 8 × 4 elements:
/// max |tip_red − tip_full| over the run within 1 % of max |tip_full| (the criterion; measured
/// 1e-6 to 2e-5), with Newton converging in at most 8 iterations a step (measured 4 to 7; before the
/// constraint gradients carried the rotation's Jacobian the reduced model took up to 27 at load 3).
/// Both models reach the end (before the frame updates mapped rotation rates exactly, the reduced
/// model failed at t = 24.6 s on 2 × 10 at load 1, and the full one too once the symmetry was broken).
/// The full model's end state against the elastica: within 1 % of L from 4 substructures on
/// (measured 7.6e-4 L at load 1 and 3.6e-3 L at load 3 on 4 × 5), and closer with more.
#[test]
fn reduced_model_follows_the_full_model_under_large_deflection() {
    use flexblade::scene::Reduction;
    for load in [1.0, 3.0] {
        let (xe, ze) = elastica(load);
        let mut previous = f64::INFINITY;
        for (nb, ne) in [(2, 10), (4, 5), (8, 4)] {
            let (full, it_full) = ramp_run(load, nb, ne, Reduction::Full).unwrap_or_else(|e| panic!("full FE, {nb} x {ne}, load {load}: {e}"));
            let (red, it_red) = ramp_run(load, nb, ne, Reduction::FixedFixed).unwrap_or_else(|e| panic!("fixed-fixed, {nb} x {ne}, load {load}: {e}"));
            let scale = full.iter().map(|t| t[0].abs()).fold(0.0, f64::max);
            let dev = full.iter().zip(&red).map(|(a, b)| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()).fold(0.0, f64::max) / scale;
            let end = full.last().unwrap();
            let err = ((end[0] / 10.0 - xe).powi(2) + (end[2] / 10.0 - ze).powi(2)).sqrt();
            eprintln!("load {load}, {nb} x {ne}: reduced against full {dev:.2e}; full against the elastica {err:.2e} L; iterations full {it_full}, reduced {it_red}");
            assert!(dev <= 1e-2, "load {load}, {nb} x {ne}: the reduced model's tip departs from the full model's by {dev:.3e} of its maximum");
            assert!(it_red <= 8 && it_full <= 8, "load {load}, {nb} x {ne}: Newton took {it_red} (reduced) and {it_full} (full) iterations in a step");
            assert!(err < previous, "load {load}: the full model's error to the elastica does not fall with substructures ({err} after {previous})");
            if nb >= 4 {
                assert!(err <= 1e-2, "load {load}, {nb} x {ne}: the full model's tip is {err:.3e} L from the elastica");
            }
            previous = err;
        }
    }
}
