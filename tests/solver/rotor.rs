//! The blade's rigid inertia about x̄1 (`blade.inertia_x1`), the interface Jacobian of a rotor
//! master (examples/rotor3.py).
//!
//! References, independent of the solver:
//! - a uniform blade of mass per length μ on a hub of radius h: ∫ μ r² dr = μ((h + L)³ − h³)/3
//!   (no section rotary inertia across the blade: the Bernoulli-Euler mass has none);
//! - conservation: a blade spinning freely on the hinge carries H1 = I Ω about x̄1.

use flexblade::beam::UniformBlade;
use flexblade::scene::{BladeSource, Inputs, Reduction, RootJoint, Scene, SceneConfig};

const L: f64 = 10.0;

fn blade(e: f64) -> UniformBlade {
    UniformBlade { length: L, area: 0.05, i1: 1.6e-3, i2: 4e-4, k: 1e-3, twist: 0.0, e, g: e / 2.6, rho: 2000.0 }
}

fn config(hub: f64, e: f64, reduction: Reduction) -> SceneConfig {
    SceneConfig {
        blade: BladeSource::Uniform(blade(e)),
        root_joint: RootJoint::Hinge,
        substructures: 2,
        elements: 10,
        scene_load: false,
        load_radius: 0.8 * L,
        hub_radius: hub,
        reduction,
        ..SceneConfig::default()
    }
}

#[test]
fn inertia_about_the_rotor_axis_is_mu_r_squared() {
    let b = blade(3e10);
    let mu = b.rho * b.area;
    for reduction in [Reduction::Full, SceneConfig::default().reduction] {
        for h in [0.0, 3.0] {
            let s = Scene::new(&config(h, 3e10, reduction)).unwrap();
            let got = s.outputs().inertia_x1;
            let want = mu * ((h + L).powi(3) - h.powi(3)) / 3.0;
            eprintln!("{reduction:?}, h = {h} m: I = {got:.6} kg m², μ((h+L)³ − h³)/3 = {want:.6} ({:+.1e})", got / want - 1.0);
            // Gauss quadrature of μ s3² is exact on each element; only rounding remains.
            assert!((got / want - 1.0).abs() < 1e-10, "{reduction:?}, h = {h}: {got} against {want}");
        }
    }
}

#[test]
fn inertia_is_the_angular_momentum_of_a_rigid_spin() {
    // A stiff blade spinning freely on the hinge: H1 / Ω is its rigid inertia.
    for h in [0.0, 3.0] {
        let cfg = SceneConfig { rotor_speed0: 1.5, ..config(h, 3e13, SceneConfig::default().reduction) };
        let mut s = Scene::new(&cfg).unwrap();
        let inputs = Inputs::default();
        s.set_initial_inputs(&inputs).unwrap();
        for _ in 0..50 {
            s.advance(0.02, &inputs).unwrap();
        }
        let o = s.outputs();
        let ratio = o.angular_momentum / o.rotor_speed;
        eprintln!("h = {h} m: H1/Ω = {ratio:.4} kg m², blade.inertia_x1 = {:.4} ({:+.1e})", o.inertia_x1, ratio / o.inertia_x1 - 1.0);
        assert!((ratio / o.inertia_x1 - 1.0).abs() < 1e-3, "h = {h}: H1/Ω = {ratio}, I = {}", o.inertia_x1);
    }
}
