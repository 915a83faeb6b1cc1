//! Root loads of the trapezoidal rule (Newmark at α = 0): the raw multipliers of the index-3
//! equations carry an error that alternates in sign from step to step, undamped, and does not shrink
//! with Δt (Cardona & Géradin 1989); the outputs read the multipliers of the index-1 equations at the
//! step's position and velocity (`System::consistent_multipliers`), which converge with them.

use flexblade::scene::{Inputs, Scene, SceneConfig};

type Sample = ([f64; 3], [f64; 3]);

/// The Section 5 speed-up at α = 0 to 8 s, sampled every 0.04 s: (root force as output, raw root
/// force from the step's own multipliers).
fn speed_up(dt: f64) -> Vec<Sample> {
    let mut s = Scene::new(&SceneConfig { alpha: 0.0, dt, newton_tol: 1e-12, ..SceneConfig::default() }).unwrap();
    (0..200)
        .map(|_| {
            s.advance(0.04, &Inputs::default()).unwrap();
            (s.loads_and_motion().root_force, s.raw_root_force())
        })
        .collect()
}

fn dist(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// RMS over the samples after 0.1 s of the distance between two runs, (output, raw).
fn rms(x: &[Sample], r: &[Sample]) -> (f64, f64) {
    let n = (x.len() - 2) as f64;
    let ms = |f: &dyn Fn(&Sample, &Sample) -> f64| (x[2..].iter().zip(&r[2..]).map(|(a, b)| f(a, b).powi(2)).sum::<f64>() / n).sqrt();
    (ms(&|a, b| dist(&a.0, &b.0)), ms(&|a, b| dist(&a.1, &b.1)))
}

/// The raw root force minus the output one, with the communication step equal to Δt, over 2 s of the
/// speed-up: it alternates in sign at every step of the second second (measured: every one), and it
/// grows as Δt shrinks (edgewise component: 1e-3 N at Δt = 5e-3 s, 0.53 N at 1.25e-3 s, 85 N at
/// 3.125e-4 s over 4 s): the trapezoidal rule's undamped multiplier mode, excited by what each step
/// leaves (Newton's remainder times M/(βΔt²)). The same mode is the multipliers' ringing at small Δt.
#[test]
fn raw_multipliers_alternate_at_alpha_zero() {
    let amplitude = |dt: f64| {
        let mut s = Scene::new(&SceneConfig { alpha: 0.0, dt, ..SceneConfig::default() }).unwrap();
        let d: Vec<f64> = (0..(2.0 / dt).round() as usize)
            .map(|_| {
                s.advance(dt, &Inputs::default()).unwrap();
                s.raw_root_force()[1] - s.loads_and_motion().root_force[1]
            })
            .collect();
        let tail = &d[d.len() / 2..];
        let alternating = tail.windows(2).filter(|w| w[0] * w[1] < 0.0).count() as f64 / (tail.len() - 1) as f64;
        assert!(alternating >= 0.99, "Δt = {dt}: the raw multipliers' error alternates in only {alternating:.3} of the steps");
        tail.iter().map(|x| x.abs()).fold(0.0, f64::max)
    };
    let (coarse, fine) = (amplitude(1.25e-3), amplitude(3.125e-4));
    assert!(fine > coarse, "the alternation should not shrink with Δt: {coarse:.3e} N at 1.25e-3 s, {fine:.3e} N at 3.125e-4 s");
}

/// The output root force at α = 0 converges in Δt: the RMS differences between successive halvings
/// (Δt = 0.04 to 3.125e-4 s) shrink at every halving and by more than 100× over the range (measured
/// 6.47, 1.96, 1.10, 0.82, 0.24, 0.086, 0.034 N, on 3.2e5 N; generalized-α at ρ∞ = 0.5, whose raw
/// loads converge, gives 9.6, 2.5, 1.0, 0.97, 0.34, 0.10, 0.047 N, the same plateau at 0.01-0.005 s,
/// where the steps begin to resolve the blade's axial and edgewise ringing). The raw multipliers of
/// the same runs do not converge: their differences grow again from Δt = 2.5e-3 s (1.4, 25, 262 N).
#[test]
fn consistent_root_loads_converge_at_alpha_zero() {
    let dts = [0.04, 0.02, 0.01, 0.005, 0.0025, 0.00125, 6.25e-4, 3.125e-4];
    let runs: Vec<_> = dts.iter().map(|&dt| speed_up(dt)).collect();
    let d: Vec<(f64, f64)> = runs.windows(2).map(|w| rms(&w[0], &w[1])).collect();
    eprintln!("successive RMS differences (output, raw), N: {d:.3?}");
    for (k, w) in d.windows(2).enumerate() {
        assert!(w[1].0 < w[0].0, "output root force: the difference grows from Δt = {} to {} s: {:.3e} -> {:.3e} N", dts[k], dts[k + 1], w[0].0, w[1].0);
    }
    let n = d.len() - 1;
    assert!(d[n].0 < 1e-2 * d[0].0, "output root force converges by only {:.3e} over the range", d[n].0 / d[0].0);
    assert!(d[n].1 > d[4].1, "the raw multipliers were expected not to converge ({:.3e} N at 2.5e-3 s, {:.3e} N at 6.25e-4 s)", d[4].1, d[n].1);
}
