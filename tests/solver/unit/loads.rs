//! Unit tests of `src/loads.rs`.

use flexblade::loads::*;
use nalgebra::Vector3;

#[test]
fn eq55_values_as_restated() {
    let l = SceneLoad::default();
    // Peak of the speed-up at t1/2: ½ P0 (1 − cos π) = P0, edgewise in the moving frame.
    assert!((l.at(5.0).0[1] - l.p0).abs() < 1e-9);
    assert_eq!(l.at(5.0).1, Vector3::zeros());
    // Ramp: P1 (2τ − τ²) at τ = ½ is ¾ P1, and P1 at t2, along the fixed x̄1.
    assert!((l.at(15.0).1[0] - 0.75 * l.p1).abs() < 1e-9);
    assert!((l.at(20.0).1[0] - l.p1).abs() < 1e-9);
    // Operating load: its mean over a period of Ωn is P1 (1 − p).
    let period = 2.0 * std::f64::consts::PI / l.omega_n;
    let n = 1000;
    let mean: f64 = (0..n).map(|k| l.at(20.0 + (k as f64 + 0.5) * period / n as f64).1[0]).sum::<f64>() / n as f64;
    assert!((mean - l.p1 * (1.0 - l.p)).abs() < 1e-6 * l.p1);
}
