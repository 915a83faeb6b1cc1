//! A uniform clamped cantilever of 20 elements against the Euler-Bernoulli closed forms, and the
//! rigid-body identities of a free substructure.
//!
//! References (textbook closed forms, e.g. Meirovitch, "Fundamentals of Vibrations", or Blevins,
//! "Formulas for Natural Frequency and Mode Shape", Table 8-1):
//! - bending: ω_i = (β_i L)² / L² · √(E I / μ), with β_i L the roots of cos βL cosh βL = −1;
//! - St. Venant torsion of a clamped-free shaft: ω_1 = (π / 2L) √(G K / (ρ (I1' + I2')));
//! - static tip loads: u = P L³ / (3 E I), φ = P L² / (2 E I), twist T L / (G K), stretch P L / (E A).

use faer::Mat;
use faer::linalg::solvers::Solve;
use flexblade::beam::{BladeTable, UniformBlade};
use flexblade::modal;
use flexblade::substructure::Substructure;

/// The roots of cos βL cosh βL = −1 (to 9 digits; they are re-derived by bisection in
/// `beta_l_roots_are_those_of_the_frequency_equation` below).
const BETA_L: [f64; 3] = [1.875_104_07, 4.694_091_13, 7.854_757_44];

const ELEMENTS: usize = 20;

/// A 10 m beam with the flapwise stiffness E I2' four times below the edgewise E I1', so that the
/// edgewise frequencies are twice the flapwise ones and every analytical frequency has a distinct FE
/// neighbour (flap 12.2, 76.3, 213.7; edge 24.4, 152.7, 427.4; torsion 266.8; axial 608 rad/s).
fn beam(twist_deg: f64) -> UniformBlade {
    UniformBlade { length: 10.0, area: 0.05, i1: 1.6e-3, i2: 4e-4, k: 1e-3, twist: twist_deg.to_radians(), e: 3e10, g: 3e10 / 2.6, rho: 2000.0 }
}

fn body(u: &UniformBlade) -> Substructure {
    let table = BladeTable::uniform(u).unwrap();
    Substructure::fe(&table, 0.0, ELEMENTS, u.length / ELEMENTS as f64, 0.0, 0.0, 0.0)
}

/// The DOF kept when node 0 is clamped.
fn free_dofs(b: &Substructure) -> Vec<usize> {
    (6..b.n).collect()
}

/// Circular frequencies and mode shapes (columns over the free DOF) of the clamped body.
fn clamped_modes(b: &Substructure) -> (Vec<f64>, Mat<f64>) {
    let keep = free_dofs(b);
    let (vals, vecs) = modal::generalized_eigen(&modal::restrict(&b.ke.to_dense(), &keep), &modal::restrict(&b.mass.to_dense(), &keep)).unwrap();
    (vals.into_iter().map(|l| l.max(0.0).sqrt()).collect(), vecs)
}

/// The index of the computed frequency nearest to `target`.
fn nearest(freqs: &[f64], target: f64) -> usize {
    (0..freqs.len()).min_by(|&a, &b| (freqs[a] - target).abs().total_cmp(&(freqs[b] - target).abs())).unwrap()
}

/// Σ over nodes of the squared displacement along the unit direction `d` (in the x1, x2 plane),
/// as a fraction of the squared transverse displacement: 1 for a mode that bends purely along d.
fn plane_fraction(mode: &Mat<f64>, col: usize, d: [f64; 2]) -> f64 {
    // Free-DOF vector: node k (1..=20) has its u1, u2 at 6 (k − 1), 6 (k − 1) + 1.
    let (mut along, mut total) = (0.0, 0.0);
    for k in 0..ELEMENTS {
        let (u1, u2) = (mode[(6 * k, col)], mode[(6 * k + 1, col)]);
        along += (d[0] * u1 + d[1] * u2).powi(2);
        total += u1 * u1 + u2 * u2;
    }
    along / total
}

fn check_bending(twist_deg: f64) {
    let u = beam(twist_deg);
    let (freqs, modes) = clamped_modes(&body(&u));
    let mu = u.rho * u.area;
    let (s, c) = u.twist.sin_cos();
    // Principal directions (src/beam/element.rs): E I2' resists the displacement along
    // e1' = (cos φ, −sin φ) (flap), E I1' the displacement along e2' = (sin φ, cos φ) (edge).
    for (plane, ei, dir) in [("flap", u.e * u.i2, [c, -s]), ("edge", u.e * u.i1, [s, c])] {
        for (i, bl) in BETA_L.iter().enumerate() {
            let exact = bl * bl / (u.length * u.length) * (ei / mu).sqrt();
            let j = nearest(&freqs, exact);
            let rel = (freqs[j] - exact) / exact;
            let frac = plane_fraction(&modes, j, dir);
            eprintln!("twist {twist_deg:>4}°  {plane} {}: FE {:.6} rad/s, Euler-Bernoulli {exact:.6}, rel {rel:+.2e}, in-plane {frac:.12}", i + 1, freqs[j]);
            // 1e-4: 20 cubic Hermite elements with consistent mass are accurate to O((β h)⁴);
            // for the third mode (β h = 0.39) this is about 2e-5.
            assert!(rel.abs() < 1e-4, "{plane} mode {} (twist {twist_deg}°): {} against {exact} ({rel:e})", i + 1, freqs[j]);
            // The matched mode must bend in the expected principal plane (a uniform beam's planes
            // decouple exactly, so this is 1 to round-off).
            assert!(frac > 1.0 - 1e-9, "{plane} mode {} (twist {twist_deg}°) is not in its principal plane: fraction {frac}", i + 1);
        }
    }
}

#[test]
fn bending_frequencies_match_euler_bernoulli() {
    check_bending(0.0);
}

#[test]
fn bending_frequencies_match_euler_bernoulli_with_pretwist() {
    check_bending(30.0);
}

#[test]
fn beta_l_roots_are_those_of_the_frequency_equation() {
    // Guards the constants above: bisection on f(x) = cos x cosh x + 1 in brackets around each root.
    let f = |x: f64| x.cos() * x.cosh() + 1.0;
    for (&r, (a0, b0)) in BETA_L.iter().zip([(1.5, 2.5), (4.0, 5.0), (7.5, 8.5)]) {
        let (mut a, mut b) = (a0, b0);
        for _ in 0..100 {
            let m = 0.5 * (a + b);
            if f(a) * f(m) <= 0.0 { b = m } else { a = m }
        }
        assert!((0.5 * (a + b) - r).abs() < 1e-8, "root {r} against {}", 0.5 * (a + b));
    }
}

#[test]
fn first_torsion_frequency_matches_the_shaft_formula() {
    let u = beam(0.0);
    let b = body(&u);
    let (freqs, modes) = clamped_modes(&b);
    let exact = std::f64::consts::PI / (2.0 * u.length) * (u.g * u.k / (u.rho * (u.i1 + u.i2))).sqrt();
    let j = nearest(&freqs, exact);
    let rel = (freqs[j] - exact) / exact;
    // The matched mode must be torsion: all of its M-norm (= 1) in the φ3 DOF.
    let m = modal::restrict(&b.mass.to_dense(), &free_dofs(&b));
    let mut phi3_energy = 0.0;
    for p in (5..m.nrows()).step_by(6) {
        for q in (5..m.nrows()).step_by(6) {
            phi3_energy += modes[(p, j)] * m[(p, q)] * modes[(q, j)];
        }
    }
    eprintln!("torsion 1: FE {:.6} rad/s, exact {exact:.6}, rel {rel:+.2e}, φ3 share of the modal mass {phi3_energy:.12}", freqs[j]);
    // 1e-3: linear torsion elements with consistent inertia overestimate by about (k h)² / 24 with
    // k h = π / 40, i.e. 2.6e-4.
    assert!(rel.abs() < 1e-3, "torsion: {} against {exact} ({rel:e})", freqs[j]);
    assert!((phi3_energy - 1.0).abs() < 1e-9, "mode {j} is not pure torsion ({phi3_energy})");
}

/// Solves Ke_ff y = f for the clamped body with a load vector over the free DOF.
fn static_solve(b: &Substructure, load: &[(usize, f64)]) -> Vec<f64> {
    let keep = free_dofs(b);
    let k = modal::restrict(&b.ke.to_dense(), &keep);
    let mut f = Mat::<f64>::zeros(keep.len(), 1);
    for &(dof, v) in load {
        f[(dof - 6, 0)] = v;
    }
    let y = k.partial_piv_lu().solve(&f);
    (0..keep.len()).map(|i| y[(i, 0)]).collect()
}

#[test]
fn static_tip_loads_match_beam_theory() {
    let u = beam(0.0);
    let b = body(&u);
    let l = u.length;
    let tip = 6 * ELEMENTS; // first DOF of the tip node in the full numbering
    let at = |y: &[f64], c: usize| y[tip + c - 6];
    let (p, t) = (1.0e4, 2.0e3);
    let check = |what: &str, got: f64, exact: f64| {
        let rel = (got - exact) / exact;
        eprintln!("{what}: {got:.15e} against {exact:.15e} ({rel:+.1e})");
        // 1e-9: Hermite cubics contain the exact cubic deflection and linear elements the exact linear
        // twist and stretch, so the nodal values are exact; only round-off remains (the condition
        // number of the 126-DOF stiffness is about 1e7).
        assert!(rel.abs() < 1e-9, "{what}: {got} against {exact} ({rel:e})");
    };
    // Flapwise tip force along x1 (E I2'): u1 = P L³ / 3 E I2, φ2 = du1/dx3 = P L² / 2 E I2.
    let y = static_solve(&b, &[(tip, p)]);
    check("flap tip u1", at(&y, 0), p * l.powi(3) / (3.0 * u.e * u.i2));
    check("flap tip φ2", at(&y, 4), p * l * l / (2.0 * u.e * u.i2));
    // Edgewise tip force along x2 (E I1'): u2 = P L³ / 3 E I1, φ1 = −du2/dx3.
    let y = static_solve(&b, &[(tip + 1, p)]);
    check("edge tip u2", at(&y, 1), p * l.powi(3) / (3.0 * u.e * u.i1));
    check("edge tip φ1", at(&y, 3), -p * l * l / (2.0 * u.e * u.i1));
    // Tip torque about x3 and an axial tip force.
    let y = static_solve(&b, &[(tip + 5, t)]);
    check("tip twist φ3", at(&y, 5), t * l / (u.g * u.k));
    let y = static_solve(&b, &[(tip + 2, p)]);
    check("tip stretch u3", at(&y, 2), p * l / (u.e * u.area));
}

#[test]
fn free_substructure_has_exactly_six_rigid_body_modes() {
    for twist in [0.0, 30.0] {
        let b = body(&beam(twist));
        let (vals, _) = modal::generalized_eigen(&b.ke.to_dense(), &b.mass.to_dense()).unwrap();
        let top = vals.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        // Zero-energy modes: λ below 1e-8 of the largest. Round-off puts true zeros near 1e-16 of
        // the largest; the first free-free bending mode (β L = 4.730) sits at about 2e-6 of it.
        let zero = vals.iter().filter(|v| v.abs() < 1e-8 * top).count();
        eprintln!("twist {twist}°: λ1..8 / λmax = {:?}", vals[..8].iter().map(|v| v / top).collect::<Vec<_>>());
        assert_eq!(zero, 6, "twist {twist}°: {zero} zero-energy modes, expected 6");
        let worst_zero = vals[..6].iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(worst_zero < 1e-14 * top, "twist {twist}°: rigid-body eigenvalues up to {worst_zero:e} (largest {top:e})");
        assert!(vals[6] > 1e-7 * top, "twist {twist}°: the 7th eigenvalue {} is not well above zero (largest {top})", vals[6]);
        let u = beam(twist);
        let mu = u.rho * u.area;
        let first_free = (4.730_040_745f64).powi(4) / u.length.powi(4) * u.e * u.i2 / mu;
        let rel = (vals[6] - first_free) / first_free;
        // The 7th is the first free-free flap bending mode (β L = 4.7300), to the FE accuracy.
        assert!(rel.abs() < 1e-4, "twist {twist}°: 7th eigenvalue {} against free-free bending {first_free}", vals[6]);
    }
}

#[test]
fn rigid_motion_gives_zero_strain_energy() {
    for twist in [0.0, 30.0] {
        let b = body(&beam(twist));
        // u = a + b × x, φ = b at every node, x = (0, 0, s3): a small rigid motion.
        let (a, w) = ([1e-3, -2e-3, 3e-3], [4e-4, -5e-4, 6e-4]);
        let mut y = vec![0.0; b.n];
        for k in 0..=ELEMENTS {
            let s3 = b.mesh.node_s3(k);
            let cross = [w[1] * s3, -w[0] * s3, 0.0];
            for i in 0..3 {
                y[6 * k + i] = a[i] + cross[i];
                y[6 * k + 3 + i] = w[i];
            }
        }
        let energy = 0.5 * b.ke.quad(&y, &y);
        // Scale: the energy such a displacement vector could carry, ½ max|Ke| |y|².
        let scale = 0.5 * b.ke.max_abs() * y.iter().map(|v| v * v).sum::<f64>();
        eprintln!("twist {twist}°: rigid-motion strain energy {energy:e} J, scale {scale:e} J");
        assert!(energy.abs() < 1e-12 * scale, "twist {twist}°: rigid motion has strain energy {energy} (scale {scale})");
        // The identity must be able to fail: flipping the sign convention of φ1 (φ1 = +du2/dx3)
        // makes the same motion strain the beam.
        let mut wrong = y.clone();
        for k in 0..=ELEMENTS {
            wrong[6 * k + 3] = -w[0];
        }
        assert!(0.5 * b.ke.quad(&wrong, &wrong) > 1e-6 * scale, "the strain-energy check cannot tell a wrong φ1 sign");
    }
}
