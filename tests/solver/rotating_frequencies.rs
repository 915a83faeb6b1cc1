//! Rotating-blade frequencies (issue 18): a uniform clamped blade spinning about x̄1 (Wright, Smith,
//! Thresher & Wang, "Vibration modes of centrifugally stiffened beams", ASME J. Appl. Mech. 49 (1982)
//! 197-202; the case Bir tabulates to verify BModes, NREL/CP-500-44749, 2009).
//!
//! Three independent routes to the same frequencies:
//! - a Rayleigh-Ritz solution of the rotating Euler-Bernoulli beam written here (Legendre basis,
//!   spectral accuracy), itself checked against the closed form at rest (cos βL cosh βL = −1) and
//!   against Wright et al.'s values at Ω̄ = 12 as Bir tabulates them;
//! - the FMU's own fixed-base modal analysis (Eq. 56 with Kg) of the FE model;
//! - the FE model's time response to a tip pulse while it spins, frequencies from a least-squares
//!   damped-sinusoid fit over more than 20 periods.
//!
//! The blade: L = 31.623 m, μ = 100 kg/m, E I flap 1e8 N m² (so √(E I / μ L⁴) = 1 s⁻¹ and the flap
//! frequencies in rad/s are Wright's nondimensional ones), E I edge 1e9, G J 1e7.

use flexblade::beam::UniformBlade;
use flexblade::scene::{BladeSource, Inputs, Integrator, Reduction, RootJoint, Scene, SceneConfig};

const LENGTH: f64 = 31.623;

/// Legendre polynomial P_k and its first two derivatives at x, for k = 0..n.
fn legendre(n: usize, x: f64) -> Vec<[f64; 3]> {
    let mut p = vec![[1.0, 0.0, 0.0], [x, 1.0, 0.0]];
    for k in 1..n {
        let (a, b) = (p[k], p[k - 1]);
        let kf = k as f64;
        let v = ((2.0 * kf + 1.0) * x * a[0] - kf * b[0]) / (kf + 1.0);
        let d = b[1] + (2.0 * kf + 1.0) * a[0];
        let dd = b[2] + (2.0 * kf + 1.0) * a[1];
        p.push([v, d, dd]);
    }
    p.truncate(n + 1);
    p
}

/// Gauss-Legendre nodes and weights on [0, 1].
fn gauss(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            for _ in 0..50 {
                let p = legendre(n, x);
                x -= p[n][0] / p[n][1];
            }
            let d = legendre(n, x)[n][1];
            (0.5 * (1.0 - x), 1.0 / ((1.0 - x * x) * d * d))
        })
        .collect()
}

/// Nondimensional frequencies ω/√(EI/μL⁴) of the uniform rotating cantilever at Ω̄ = Ω/√(EI/μL⁴):
/// EI w'''' − (T w')' − s μ Ω² w = μ ω² w with T = ½ μ Ω² (L² − x²), s = 0 out of the rotation
/// plane (flap) and 1 in it (lag, the centrifugal softening). Rayleigh-Ritz with w = ξ² P_k(2ξ − 1),
/// k < 18, and 40-point Gauss quadrature (exact for these polynomial integrands).
fn spectral_frequencies(omega_bar: f64, in_plane: bool) -> Vec<f64> {
    let nb = 18;
    let q = gauss(40);
    let mut k = faer::Mat::<f64>::zeros(nb, nb);
    let mut m = faer::Mat::<f64>::zeros(nb, nb);
    for &(xi, w) in &q {
        let p = legendre(nb, 2.0 * xi - 1.0);
        let f: Vec<[f64; 3]> = (0..nb).map(|j| {
            let [v, d, dd] = p[j];
            // w = ξ² P(2ξ − 1): w' = 2ξ P + 2ξ² P', w'' = 2P + 8ξ P' + 4ξ² P''.
            [xi * xi * v, 2.0 * xi * v + 2.0 * xi * xi * d, 2.0 * v + 8.0 * xi * d + 4.0 * xi * xi * dd]
        }).collect();
        let t = 0.5 * omega_bar * omega_bar * (1.0 - xi * xi);
        let s = if in_plane { omega_bar * omega_bar } else { 0.0 };
        for i in 0..nb {
            for j in 0..nb {
                k[(i, j)] += w * (f[i][2] * f[j][2] + t * f[i][1] * f[j][1] - s * f[i][0] * f[j][0]);
                m[(i, j)] += w * f[i][0] * f[j][0];
            }
        }
    }
    flexblade::modal::frequencies(&k, &m).unwrap()
}

/// βL of the clamped-free beam at rest: the roots of cos x cosh x = −1, by bisection.
fn clamped_free_roots() -> [f64; 3] {
    let f = |x: f64| x.cos() * x.cosh() + 1.0;
    [(1.0, 3.0), (4.0, 6.0), (7.0, 9.0)].map(|(mut a, mut b)| {
        for _ in 0..100 {
            let c = 0.5 * (a + b);
            if f(a) * f(c) <= 0.0 { b = c } else { a = c }
        }
        0.5 * (a + b)
    })
}

/// The independent solution against the closed form at rest (1e-9) and Wright et al. at Ω̄ = 12
/// (13.1702, 37.6031, 79.6145 as tabulated, to their 6 digits); in the rotation plane the centrifugal
/// softening shifts ω² by exactly Ω̄² (the same operator minus μΩ²).
#[test]
fn the_reference_solution_reproduces_the_closed_form_and_wright() {
    let at_rest = spectral_frequencies(0.0, false);
    for (f, b) in at_rest.iter().zip(clamped_free_roots()) {
        assert!((f - b * b).abs() < 1e-9 * b * b, "at rest: {f} against (βL)² = {}", b * b);
    }
    let wright = [13.1702, 37.6031, 79.6145];
    let spun = spectral_frequencies(12.0, false);
    for (f, w) in spun.iter().zip(wright) {
        assert!((f - w).abs() < 6e-5, "Ω̄ = 12: {f} against Wright et al. {w}");
    }
    let lag = spectral_frequencies(12.0, true);
    for (l, f) in lag.iter().zip(&spun).take(3) {
        assert!((l * l - (f * f - 144.0)).abs() < 1e-8 * f * f, "lag {l} against √(ω² − Ω̄²) of {f}");
    }
}

fn blade(gj: f64) -> UniformBlade {
    // E = 1e10, ρ = 1000: A = 0.1 m² (μ = 100 kg/m), I2' = 1e-2 (flap 1e8), I1' = 0.1 (edge 1e9).
    UniformBlade { length: LENGTH, area: 0.1, i1: 0.1, i2: 0.01, k: gj / (1e10 / 2.6), twist: 0.0, e: 1e10, g: 1e10 / 2.6, rho: 1000.0 }
}

/// √(E I / μ L⁴) of the flap (E I = 1e8) and edge (1e9) directions, s⁻¹.
fn scale(ei: f64) -> f64 {
    (ei / (100.0 * LENGTH.powi(4))).sqrt()
}

fn scene(gj: f64, substructures: usize, elements: usize, joint: RootJoint) -> SceneConfig {
    SceneConfig {
        blade: BladeSource::Uniform(blade(gj)),
        root_joint: joint,
        substructures,
        elements,
        scene_load: false,
        load_radius: LENGTH,
        reduction: Reduction::Full,
        ..SceneConfig::default()
    }
}

/// The FE model's fixed-base frequencies at rotor speed Ω (Eq. 56 with Kg), sorted into flap (most of
/// the modal mass in x1) and lag (in x2) modes.
fn fe_modes(cfg: &SceneConfig, omega: f64) -> (Vec<f64>, Vec<f64>) {
    let s = Scene::new(cfg).unwrap();
    let (freqs, shapes) = s.fixed_base_modes(omega).unwrap();
    let (mut flap, mut lag) = (Vec::new(), Vec::new());
    for (j, f) in freqs.iter().enumerate() {
        let share = |c: usize| (0..shapes.nrows()).filter(|i| i % 6 == c).map(|i| shapes[(i, j)].powi(2)).sum::<f64>();
        let (x1, x2, x3, t) = (share(0), share(1), share(2), share(5));
        if x1 > 0.9 * (x1 + x2 + x3) && x1 > t {
            flap.push(*f);
        } else if x2 > 0.9 * (x1 + x2 + x3) && x2 > t {
            lag.push(*f);
        }
    }
    (flap, lag)
}

/// The FMU's modal analysis of the full FE model (2 × 10 and 4 × 10 elements) against the reference
/// solution within 0.5 %: flap 1-3 at Ω̄ = 0, 2, ..., 12 (flap-scaled; Wright et al. tabulate every
/// integer), lag 1-2 at Ω̄_lag = 0, 1, 2, 3 (edge-scaled, Ω = √10 Ω̄_lag since E I edge = 10 E I flap).
/// Measured largest deviation: 1.6e-5 at 2 × 10, 1.0e-6 at 4 × 10 elements.
#[test]
fn modal_analysis_matches_the_rotating_beam() {
    for (nb, ne) in [(2, 10), (4, 10)] {
        let cfg = scene(1e7, nb, ne, RootJoint::Clamped);
        let mut worst: f64 = 0.0;
        for k in 0..=6 {
            let ob = 2.0 * k as f64;
            let (flap, _) = fe_modes(&cfg, ob * scale(1e8));
            let want = spectral_frequencies(ob, false);
            for m in 0..3 {
                let got = flap[m] / scale(1e8);
                worst = worst.max((got / want[m] - 1.0).abs());
                assert!((got / want[m] - 1.0).abs() < 5e-3, "{nb} x {ne}, Ω̄ = {ob}: flap {} {got:.5} against {:.5}", m + 1, want[m]);
            }
        }
        for k in 0..=3 {
            let ob = k as f64;
            let (_, lag) = fe_modes(&cfg, ob * scale(1e9));
            let want = spectral_frequencies(ob, true);
            for m in 0..2 {
                let got = lag[m] / scale(1e9);
                worst = worst.max((got / want[m] - 1.0).abs());
                assert!((got / want[m] - 1.0).abs() < 5e-3, "{nb} x {ne}, Ω̄_lag = {ob}: lag {} {got:.5} against {:.5}", m + 1, want[m]);
            }
        }
        eprintln!("{nb} x {ne}: largest relative deviation from the rotating beam {worst:.2e}");
    }
}

/// Frequencies (rad/s) of the damped sinusoids in samples y_k taken every `h` seconds: a least-squares
/// linear prediction of order 2p with a constant, y_k = Σ a_j y_{k−j} + c (Prony's method), whose
/// characteristic roots z = exp((−ζ ω ± i ω_d) h) give ω_d = |arg z| / h.
pub(crate) fn prony_frequencies(y: &[f64], h: f64, p: usize) -> Vec<f64> {
    let n = 2 * p;
    let rows = y.len() - n;
    let a = nalgebra::DMatrix::from_fn(rows, n + 1, |r, c| if c < n { y[r + n - 1 - c] } else { 1.0 });
    let b = nalgebra::DVector::from_fn(rows, |r, _| y[r + n]);
    let coef = a.svd(true, true).solve(&b, 1e-14).unwrap();
    // Companion matrix of z^n − a_1 z^(n−1) − ... − a_n.
    let comp = nalgebra::DMatrix::from_fn(n, n, |r, c| if r == 0 { coef[c] } else if c + 1 == r { 1.0 } else { 0.0 });
    let mut f: Vec<f64> = comp.complex_eigenvalues().iter().filter(|z| z.im > 0.0).map(|z| z.arg() / h).collect();
    f.sort_by(|a, b| a.partial_cmp(b).unwrap());
    f
}

/// The spinning blade's time response: prescribed speed brought from 0 to Ω over 5 s along a half
/// cosine, a 2 kN tip force along x̄1 from 8.00 to 8.05 s (issue 18's fast-rotation scene, but for the
/// ramp), Δt = 0.005 s, generalized-α at ρ∞ = 0.9; the tip's x̄1 sampled every 0.01 s from 8.1 s to
/// 20 s (23 periods of the first flap mode at Ω = 12).
fn tip_response(cfg: &SceneConfig, omega: f64) -> Vec<f64> {
    let cfg = SceneConfig { dt: 0.005, integrator: Integrator::GeneralizedAlpha, rho_inf: 0.9, ..cfg.clone() };
    let mut s = Scene::new(&cfg).unwrap();
    let h = 0.01;
    let mut y = Vec::new();
    for k in 1..=2000 {
        let t = k as f64 * h;
        let f = if t > 8.0 + 1e-9 && t <= 8.05 + 1e-9 { 2000.0 } else { 0.0 };
        let ramp = 0.5 * (1.0 - (std::f64::consts::PI * (t / 5.0).min(1.0)).cos());
        s.advance(h, &Inputs { f_ext: [f, 0.0, 0.0], rotor_speed_in: omega * ramp, ..Inputs::default() }).unwrap_or_else(|e| panic!("Ω = {omega}: {e}"));
        if t > 8.1 {
            y.push(s.loads_and_motion().tip[0]);
        }
    }
    y
}

/// The full FE model's first flap frequency in the time domain against its own modal analysis at the
/// same speed (Eq. 56 with Kg), within 0.3 %, for G J = 1e7 on 2 × 10 and 4 × 10 elements at
/// Ω = 0, 4, 8 and 12 rad/s (measured −2.6e-5, +6.3e-4, −4.2e-4, −7.2e-4).
///
/// With the linear ramp, whose end is a step of the angular acceleration, the blade keeps
/// ringing in lag and torsion and the flap frequency moves with that ringing: +3.4e-3 at Ω = 4 (G J
/// 1e7), and with G J = 1e5 (first torsion mode near 1.5 rad/s) −2.1e-2 at Ω = 12; the smooth ramp
/// that switches the ringing off brings them to +6.3e-4 and −1.9e-3. The remaining shift is below
/// 1e-3 at every speed.
#[test]
fn spinning_blade_rings_at_its_modal_frequency() {
    for (nb, ne) in [(2, 10), (4, 10)] {
        for omega in [0.0, 4.0, 8.0, 12.0] {
            let modal = fe_modes(&scene(1e7, nb, ne, RootJoint::Clamped), omega).0[0];
            let y = tip_response(&scene(1e7, nb, ne, RootJoint::PrescribedSpeed), omega);
            let f = prony_frequencies(&y, 0.01, 10);
            let got = f.iter().copied().fold(f64::NAN, |b, x| if b.is_nan() || (x - modal).abs() < (b - modal).abs() { x } else { b });
            eprintln!("{nb} x {ne}, Ω = {omega}: time domain {got:.5} rad/s, modal analysis {modal:.5} ({:+.2e}); fitted {f:.4?}", got / modal - 1.0);
            assert!((got / modal - 1.0).abs() < 3e-3, "{nb} x {ne}, Ω = {omega}: time domain {got} against the modal analysis {modal}");
        }
    }
}

/// The default reduced model (Craig-Bampton 3 + 12, 2 x 10 elements) with its modes built at the
/// scene's speed (`modes_omega` = Ω) against the full FE model in the time domain: first flap frequency
/// within 1 % at Ω = 0, 4, 8 and 12 rad/s (measured within 1e-3; at 12 rad/s 13.1709 against 13.1607).
/// (The 5.8 % at 12 rad/s with modes built at 1.6 rad/s is gone with the frame-update fixes:
/// the modes' speed moves this blade's reduced fixed-base frequencies by less than 1e-3 up to
/// 12 rad/s, tests/solver/modes_speed.rs.)
#[test]
fn reduced_model_rings_with_the_full_one() {
    for omega in [0.0, 4.0, 8.0, 12.0] {
        let full = scene(1e7, 2, 10, RootJoint::PrescribedSpeed);
        let red = SceneConfig { reduction: Reduction::FixedFixed, modes_omega: Some(omega), ..full.clone() };
        let first = |cfg: &SceneConfig| {
            let expect = fe_modes(&scene(1e7, 2, 10, RootJoint::Clamped), omega).0[0];
            prony_frequencies(&tip_response(cfg, omega), 0.01, 10).into_iter().fold(f64::NAN, |b, x| if b.is_nan() || (x - expect).abs() < (b - expect).abs() { x } else { b })
        };
        let (f, r) = (first(&full), first(&red));
        eprintln!("Ω = {omega}: full {f:.5}, reduced {r:.5} ({:+.2e})", r / f - 1.0);
        assert!((r / f - 1.0).abs() < 1e-2, "Ω = {omega}: reduced {r} against full {f}");
    }
}
