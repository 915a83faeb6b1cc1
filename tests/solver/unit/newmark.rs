//! Unit tests of `src/newmark.rs`.

use flexblade::newmark::*;

#[test]
fn trapezoidal_rule_is_undamped_and_alpha_damps() {
    let n0 = Newmark::new(0.0);
    assert!((n0.spectral_radius(5.0, 0.02) - 1.0).abs() < 1e-12);
    let n = Newmark::new(0.08);
    let r = n.spectral_radius(5.0, 0.02);
    assert!(r < 1.0 && r > 0.99, "{r}");
}

/// Chung & Hulbert: the spectral radius tends to ρ∞ as ω Δt → ∞ and to 1 as ω Δt → 0; ρ∞ = 1 is the
/// trapezoidal rule's amplification; Newmark at α has ρ∞ = (1 − α)/(1 + α) (so generalized-α at
/// that ρ∞ damps the highest frequencies as much).
#[test]
fn generalized_alpha_has_its_high_frequency_spectral_radius() {
    for rho in [0.0, 0.3, 0.5, 0.852, 0.9, 1.0] {
        let ga = Newmark::generalized_alpha(rho);
        // At ρ∞ = 0 the eigenvalues approach 0 slowly (a defective limit), so the bound is 1e-3.
        let r = ga.spectral_radius(1e8, 1.0);
        assert!((r - rho).abs() < 1e-3, "ρ∞ = {rho}: spectral radius {r} at ω Δt = 1e8");
        let low = ga.spectral_radius(1e-3, 1.0);
        assert!((low - 1.0).abs() < 1e-6, "ρ∞ = {rho}: spectral radius {low} at ω Δt = 1e-3");
    }
    let ga = Newmark::generalized_alpha(1.0);
    assert_eq!((ga.alpha_m, ga.alpha_f, ga.gamma, ga.beta), (0.5, 0.5, 0.5, 0.25));
    for alpha in [0.02, 0.08, 0.2] {
        let r = Newmark::new(alpha).spectral_radius(1e6, 1.0);
        assert!((r - (1.0 - alpha) / (1.0 + alpha)).abs() < 1e-4, "Newmark α = {alpha}: ρ∞ = {r}");
    }
}

fn oscillator_error(nm: Newmark, dt: f64) -> f64 {
    // ẍ + ω² x = 0 with x(0) = 1: error at t = 1 s.
    let w = 3.0;
    let (mut x, mut v, mut a) = ([1.0], [0.0], [-w * w]);
    let mut acc = if nm.has_pseudo_acceleration() { vec![-w * w] } else { vec![] };
    let (a0, _) = nm.coefficients(dt);
    for _ in 0..(1.0 / dt).round() as usize {
        nm.predict(dt, &mut x, &mut v, &a, &mut acc);
        let r = -a[0] - w * w * x[0];
        let dz = [r / (a0 + w * w)];
        nm.correct(dt, &dz, &mut x, &mut v, &mut a, &mut acc);
    }
    (x[0] - (w * 1.0f64).cos()).abs()
}

#[test]
fn one_dof_oscillator_follows_the_exact_solution_at_second_order() {
    let ratio = oscillator_error(Newmark::new(0.0), 0.01) / oscillator_error(Newmark::new(0.0), 0.005);
    assert!((ratio - 4.0).abs() < 0.1, "{ratio}");
    // Order ≥ 1.9: ratio ≥ 2^1.9 = 3.73 per halving (ρ∞ = 0 has the largest error constant: 4.4).
    for rho in [0.0, 0.5, 0.8, 1.0] {
        let nm = Newmark::generalized_alpha(rho);
        let ratio = oscillator_error(nm, 0.01) / oscillator_error(nm, 0.005);
        assert!((3.73..4.6).contains(&ratio), "ρ∞ = {rho}: error ratio {ratio} per halving");
    }
}

/// The damping ratios against the closed forms for small ω Δt: Newmark at α damps by ξ ≈ α ω Δt / 2
/// (first order), generalized-α by O((ω Δt)³); the trapezoidal rule not at all.
#[test]
fn numerical_damping_at_small_steps() {
    let wdt = 0.01;
    let (xi, _) = Newmark::new(0.08).numerical_damping(wdt, 1.0);
    assert!((xi / (0.08 * wdt / 2.0) - 1.0).abs() < 0.01, "Newmark α = 0.08: ξ = {xi}");
    let (xi, _) = Newmark::new(0.0).numerical_damping(wdt, 1.0);
    assert!(xi.abs() < 1e-12, "trapezoidal rule: ξ = {xi}");
    let (x1, _) = Newmark::generalized_alpha(0.852).numerical_damping(wdt, 1.0);
    let (x2, _) = Newmark::generalized_alpha(0.852).numerical_damping(2.0 * wdt, 1.0);
    assert!(x1 > 0.0 && (x2 / x1 - 8.0).abs() < 0.1, "generalized-α: ξ {x1} at ωΔt = {wdt}, {x2} at twice that");
}

/// ρ∞ = 1 with a_0 = q̈_0 is the trapezoidal rule: the same trajectory as Newmark at α = 0.
#[test]
fn generalized_alpha_at_rho_one_is_the_trapezoidal_rule() {
    let (e0, e1) = (oscillator_error(Newmark::new(0.0), 0.01), oscillator_error(Newmark::generalized_alpha(1.0), 0.01));
    assert!((e0 - e1).abs() < 1e-14, "{e0} against {e1}");
}
