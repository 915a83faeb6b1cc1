//! The hub radius: the blade root at a distance h from the rotation axis (`hub_radius`).
//!
//! References, all independent of the solver:
//! - the centrifugal axial force of a uniform blade on a hub of radius h spinning at Ω,
//!   N(x) = μ Ω² [(h + L)² − (h + x)²] / 2, and the geometric-stiffness energy ∫ N v'² of a known
//!   field v (a polynomial, integrated by Simpson's rule, exact for it);
//! - the first-order rise of the first flap frequency with the hub (Southwell with hub offset):
//!   ω² = ω0² + Ω² (K1 + K2 h/L), K2 = ∫₀¹ (1 − ξ) φ'² dξ / ∫₀¹ φ² dξ for the exact non-rotating
//!   cantilever mode φ (in flap, u1 along the rotation axis, only Kg acts);
//! - a rigid spin: the root force of a blade turning at constant Ω is m Ω² r_cm, r_cm = h + L/2;
//! - conservation: a root torque τ held for T on the hinge gives angular momentum τ T about x̄1.

use flexblade::beam::UniformBlade;
use flexblade::scene::{BladeSource, Inputs, RootJoint, Scene, SceneConfig};

const L: f64 = 10.0;

/// Edgewise stiffer than flapwise, so that the lowest mode is the first flap mode.
fn blade() -> UniformBlade {
    UniformBlade { length: L, area: 0.05, i1: 1.6e-3, i2: 4e-4, k: 1e-3, twist: 0.0, e: 3e10, g: 3e10 / 2.6, rho: 2000.0 }
}

fn scene(hub: f64, joint: RootJoint) -> Scene {
    let cfg = SceneConfig {
        blade: BladeSource::Uniform(blade()),
        root_joint: joint,
        substructures: 2,
        elements: 10,
        scene_load: false,
        load_radius: 0.8 * L,
        hub_radius: hub,
        // The full FE model: these checks are about the FE terms the hub enters (a reduced basis is
        // computed at Omega_n with the hub in Kg, so it differs slightly with the hub).
        ..SceneConfig::full_fe()
    };
    Scene::new(&cfg).unwrap()
}

/// Composite Simpson over [0, 1] with n (even) intervals.
fn simpson(f: &dyn Fn(f64) -> f64, n: usize) -> f64 {
    let h = 1.0 / n as f64;
    (0..=n).map(|i| f(i as f64 * h) * if i == 0 || i == n { 1.0 } else if i % 2 == 1 { 4.0 } else { 2.0 }).sum::<f64>() * h / 3.0
}

#[test]
fn geometric_stiffness_carries_the_hub_offset() {
    let b = blade();
    let mu = b.rho * b.area;
    for h in [0.0, 3.0] {
        let s = scene(h, RootJoint::Clamped);
        let m = &s.system().model;
        // v = (x/L)², u1 = v, φ2 = v' at every node of every body (x = r0 + s3 from the blade root).
        let mut energy = 0.0;
        for (k, body) in m.bodies.iter().enumerate() {
            let mut y = vec![0.0; body.n];
            for j in 0..body.mesh.nodes() {
                let x = body.root_radius + body.mesh.node_s3(j);
                y[6 * j] = (x / L).powi(2);
                y[6 * j + 4] = 2.0 * x / (L * L);
            }
            energy += body.kg_unit.quad(&y, &y);
            let _ = k;
        }
        let exact = L * simpson(&|xi| { let x = xi * L; 0.5 * mu * ((h + L).powi(2) - (h + x).powi(2)) * (2.0 * x / (L * L)).powi(2) }, 2000);
        eprintln!("h = {h} m: Σ yᵀ Kg y = {energy:.9e}, ∫ N v'² = {exact:.9e}");
        assert!(((energy - exact) / exact).abs() < 1e-10, "h = {h}: {energy} against {exact}");
    }
}

/// K2 of the first cantilever mode, from the exact mode shape.
fn k2_rayleigh() -> f64 {
    let b = 1.875_104_068_711_961f64;
    let sig = (b.cosh() + b.cos()) / (b.sinh() + b.sin());
    let phi = |x: f64| (b * x).cosh() - (b * x).cos() - sig * ((b * x).sinh() - (b * x).sin());
    let dphi = |x: f64| b * ((b * x).sinh() + (b * x).sin() - sig * ((b * x).cosh() - (b * x).cos()));
    simpson(&|x| (1.0 - x) * dphi(x).powi(2), 2000) / simpson(&|x| phi(x).powi(2), 2000)
}

#[test]
fn flap_frequency_rises_with_the_hub_as_southwell_with_offset() {
    let k2 = k2_rayleigh();
    let h = 2.0;
    let (f0, _) = scene(0.0, RootJoint::Clamped).fixed_base_modes(0.0).unwrap();
    let w0 = f0[0];
    let om = 0.02 * w0;
    let (a, _) = scene(0.0, RootJoint::Clamped).fixed_base_modes(om).unwrap();
    let (b, _) = scene(h, RootJoint::Clamped).fixed_base_modes(om).unwrap();
    let k2_fe = (b[0].powi(2) - a[0].powi(2)) / (om * om * h / L);
    eprintln!("ω0 = {w0:.5} rad/s; K2 from the FE model {k2_fe:.5}, from the exact mode {k2:.5}; ω1 = {:.6} (h = 0), {:.6} (h = {h})", a[0], b[0]);
    assert!(((k2_fe - k2) / k2).abs() < 2e-3, "K2 = {k2_fe} against {k2}");
    // At Ω = 0 the hub changes nothing.
    let (c, _) = scene(h, RootJoint::Clamped).fixed_base_modes(0.0).unwrap();
    for (x, y) in f0.iter().zip(&c).take(10) {
        assert!(((x - y) / x).abs() < 1e-10, "{x} against {y}");
    }
}

/// Clamped and not rotating, the blade cannot tell where the hub is: the motion relative to the root,
/// the root force and the root moment are the same with and without the hub.
///
/// Exactly so without frame updates. With them (the default) the frames follow the vibrating chord,
/// and Kg takes Ω² = ω1² + ω2² from the frame's angular velocity (README, "Geometric stiffness"),
/// as if that were a rotation about the hub axis: the hub radius then enters Kg with the frame's
/// vibration-induced ω², a second-order effect, 3e-5 of the root loads here, bounded at 1e-4.
#[test]
fn clamped_non_rotating_blade_is_unchanged_by_the_hub() {
    let h = 4.0;
    let inputs = Inputs { f_ext: [2e4, -1e4, 5e3], root_torque: 0.0, rotor_speed_in: 0.0, ..Inputs::default() };
    for (update_frames, tol) in [(false, 1e-9), (true, 1e-4)] {
        let run = |hub: f64| {
            let mut cfg = scene(hub, RootJoint::Clamped).config().clone();
            cfg.update_frames = update_frames;
            let mut s = Scene::new(&cfg).unwrap();
            s.set_initial_inputs(&inputs).unwrap();
            for _ in 0..25 {
                s.advance(0.02, &inputs).unwrap();
            }
            s.outputs()
        };
        let (oa, ob) = (run(0.0), run(h));
        eprintln!("frame updates {update_frames}: root F {:?} / {:?}, M {:?} / {:?}", oa.root_force, ob.root_force, oa.root_moment, ob.root_moment);
        let fs = oa.root_force.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let ms = oa.root_moment.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for k in 0..3 {
            assert!((oa.root_force[k] - ob.root_force[k]).abs() <= tol * fs, "F{}: {} against {}", k + 1, oa.root_force[k], ob.root_force[k]);
            assert!((oa.root_moment[k] - ob.root_moment[k]).abs() <= tol * ms, "M{}: {} against {}", k + 1, oa.root_moment[k], ob.root_moment[k]);
            let shift = if k == 2 { h } else { 0.0 };
            assert!((ob.tip[k] - oa.tip[k] - shift).abs() <= tol * L, "tip x{}: {} against {} + {shift}", k + 1, ob.tip[k], oa.tip[k]);
        }
        assert!((oa.tip_flap - ob.tip_flap).abs() <= tol * oa.tip_flap.abs() && oa.tip_flap.abs() > 1e-4);
    }
}

/// A prescribed spin at constant Ω from t = 0: once the axial transient of the initially unstretched
/// blade has died out, the root force is m Ω² r_cm along the blade.
///
/// Frames updated every step (the default). The hub gives the inner frame's origin a centripetal
/// acceleration (Ω² h = 20 m/s² here), which the frame prediction carries in moving components. The
/// force is averaged over the last 10 steps.
#[test]
fn steady_spin_root_force_is_m_omega2_rcm() {
    let b = blade();
    let m = b.rho * b.area * L;
    let om = 2.0;
    for h in [0.0, 5.0] {
        let mut cfg = scene(h, RootJoint::PrescribedSpeed).config().clone();
        cfg.rotor_speed0 = om;
        let mut s = Scene::new(&cfg).unwrap();
        let inputs = Inputs { rotor_speed_in: om, ..Inputs::default() };
        s.set_initial_inputs(&inputs).unwrap();
        let (mut along, mut across, mut n) = (0.0, 0.0f64, 0.0);
        for step in 0..150 {
            s.advance(0.02, &inputs).unwrap();
            if step >= 140 {
                let o = s.outputs();
                let psi = o.rotor_azimuth;
                let axis = [0.0, -psi.sin(), psi.cos()];
                let f = o.root_force;
                let a: f64 = (0..3).map(|k| f[k] * axis[k]).sum();
                along += a;
                across = across.max(((0..3).map(|k| (f[k] - a * axis[k]).powi(2)).sum::<f64>()).sqrt());
                n += 1.0;
            }
        }
        along /= n;
        let want = m * om * om * (h + 0.5 * L);
        let psi = s.outputs().rotor_azimuth;
        eprintln!("h = {h} m: root force along the blade {along:.3} N, m Ω² r_cm = {want:.3} N ({:+.2e}), across up to {across:.3e} N, azimuth {psi:.4} rad", (along - want) / want);
        // The blade's centrifugal stretch, μΩ²L²/(2EA)·L ≈ 1e-5 L here, is well inside the tolerance.
        assert!(((along - want) / want).abs() < 1e-3, "h = {h}: {along} N against {want} N");
        // Across the blade: the edgewise vibration that the Coriolis force of the initial centrifugal
        // stretch starts (undamped but for Newmark's α).
        assert!(across < 1e-2 * want, "h = {h}: {across} N across the blade");
        assert!((psi - om * 3.0).abs() < 1e-9, "azimuth {psi}");
    }
}

#[test]
fn hinge_with_hub_conserves_the_angular_impulse() {
    let tau = 2e4;
    let t_end = 2.0;
    let b = blade();
    let mu = b.rho * b.area;
    let mut speeds = Vec::new();
    for h in [0.0, 3.0] {
        let j = mu * ((h + L).powi(3) - h.powi(3)) / 3.0;
        let mut s = scene(h, RootJoint::Hinge);
        let inputs = Inputs { root_torque: tau, ..Inputs::default() };
        s.set_initial_inputs(&inputs).unwrap();
        for _ in 0..100 {
            s.advance(0.02, &inputs).unwrap();
        }
        let o = s.outputs();
        let (h1, w) = (o.angular_momentum, o.rotor_speed);
        eprintln!("h = {h} m: H1 = {h1:.4} N m s against τT = {:.4} ({:+.2e}); rotor speed {w:.5} rad/s against τT/J = {:.5} (rigid J = {j:.1} kg m²)", tau * t_end, (h1 - tau * t_end) / (tau * t_end), tau * t_end / j);
        assert!(((h1 - tau * t_end) / (tau * t_end)).abs() < 1e-3, "h = {h}: H1 = {h1}");
        // The blade bends edgewise under the torque, so its rate differs a little from the rigid one.
        assert!(((w - tau * t_end / j) / (tau * t_end / j)).abs() < 1e-2, "h = {h}: speed {w}");
        speeds.push(w);
    }
    // The hub moves the blade out: J grows from 33 333 to 72 333 kg m².
    assert!(speeds[1] < 0.5 * speeds[0]);
}

/// On the hinge the hub turns with the blade, and the hub arm carries the moment of the root force
/// about the hinge; `root.M` is still the moment at the blade root. A flapwise force (along x̄1, the
/// hinge axis) does not turn the hinge, so the hinged blade must report the clamped blade's root
/// loads (the clamped root's hub point is fixed, a different constraint form).
#[test]
fn hinge_root_moment_is_taken_at_the_blade_root() {
    let h = 4.0;
    let inputs = Inputs { f_ext: [3e4, 0.0, 0.0], root_torque: 0.0, rotor_speed_in: 0.0, ..Inputs::default() };
    let run = |joint: RootJoint| {
        let mut cfg = scene(h, joint).config().clone();
        cfg.update_frames = false;
        let mut s = Scene::new(&cfg).unwrap();
        s.set_initial_inputs(&inputs).unwrap();
        for _ in 0..25 {
            s.advance(0.02, &inputs).unwrap();
        }
        s.outputs()
    };
    let (c, g) = (run(RootJoint::Clamped), run(RootJoint::Hinge));
    eprintln!("clamped F {:?} M {:?}; hinge F {:?} M {:?}", c.root_force, c.root_moment, g.root_force, g.root_moment);
    let ms = c.root_moment.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let fs = c.root_force.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for k in 0..3 {
        assert!((c.root_moment[k] - g.root_moment[k]).abs() <= 1e-8 * ms, "M{}: {} against {}", k + 1, g.root_moment[k], c.root_moment[k]);
        assert!((c.root_force[k] - g.root_force[k]).abs() <= 1e-8 * fs, "F{}: {} against {}", k + 1, g.root_force[k], c.root_force[k]);
    }
    // Without the arm's term the hinge's M2 would be off by h F1, which the tolerance would see.
    assert!(h * c.root_force[0].abs() > 1e-3 * c.root_moment[1].abs() && c.root_moment[1].abs() > 1e3);
}
