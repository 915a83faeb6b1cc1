//! Prescribed hub motion (inputs `hub.x*`, `hub.theta*`, from a tower or nacelle model).
//!
//! References, independent of the hub-motion code:
//! - rotation invariance: a hub turned by R_hub with gravity g is the fixed-hub scene with gravity
//!   R_hubᵀ g, turned by R_hub (the same physics in rotated axes), at every step;
//! - Galilean invariance: once a hub moving at constant velocity has shed the transient of its
//!   ramp-up (damped blade), the blade's deflection and root loads are the fixed hub's;
//! - base acceleration: a clamped blade on a hub oscillating slowly along x̄1 pushes on the hub with
//!   −a (m + Σ_k Γ_k² ω² / (ω_k² − ω² + 2iζ_kω_kω)), the rigid m a plus the modes' dynamic
//!   amplification, from the fixed-base modes and mass matrix (a modal computation, no time stepping).

use flexblade::frame::rodrigues;
use flexblade::scene::{Inputs, Outputs, RootJoint, Scene, SceneConfig};
use nalgebra::{Matrix3, Vector3};

fn v3(a: [f64; 3]) -> Vector3<f64> {
    Vector3::from(a)
}

/// Runs `steps` steps of `dt` with the inputs of each step end from `inputs(t_end)`; the inputs at
/// t = 0 are set before the first step (the initial pose).
fn run(cfg: &SceneConfig, steps: usize, dt: f64, inputs: &dyn Fn(f64) -> Inputs) -> Vec<(Inputs, Outputs)> {
    let mut scene = Scene::new(cfg).unwrap_or_else(|e| panic!("scene: {e}"));
    scene.set_initial_inputs(&inputs(0.0)).unwrap();
    let mut out = vec![(inputs(0.0), scene.outputs())];
    for k in 1..=steps {
        let i = inputs(k as f64 * dt);
        scene.advance(dt, &i).unwrap_or_else(|e| panic!("step to {} s failed: {e}", k as f64 * dt));
        out.push((i, scene.outputs()));
    }
    out
}

fn largest(v: impl Iterator<Item = f64>) -> f64 {
    v.fold(0.0, |a, b| a.max(b.abs()))
}

#[test]
fn a_turned_hub_is_the_fixed_hub_with_gravity_turned_back() {
    // The Section 5 speed-up (P0 acts in the blade's frame) with gravity and a root torque (about the
    // hub's x1), on the hinge, the driven hinge and a hub arm: every output, turned back by R_hubᵀ, is
    // the fixed-hub run's with gravity R_hubᵀ g.
    let theta = Vector3::new(0.1, -0.25, 0.3);
    let rh = rodrigues(&theta);
    let g = Vector3::new(0.0, 0.0, -9.81);
    let cases = [
        ("hinge", SceneConfig::default(), 0.0),
        ("hinge, 3 m hub arm, full FE", SceneConfig { hub_radius: 3.0, ..SceneConfig::full_fe() }, 0.0),
        ("driven at 1.2 rad/s", SceneConfig { root_joint: RootJoint::PrescribedSpeed, rotor_speed0: 1.2, ..SceneConfig::default() }, 1.2),
    ];
    for (name, base, speed) in cases {
        let fixed = SceneConfig { gravity: (rh.transpose() * g).into(), ..base.clone() };
        let turned = SceneConfig { gravity: g.into(), ..base };
        let a = run(&fixed, 500, 0.02, &|_| Inputs { rotor_speed_in: speed, root_torque: 2e5, ..Inputs::default() });
        let b = run(&turned, 500, 0.02, &|_| Inputs { rotor_speed_in: speed, root_torque: 2e5, hub_theta: theta.into(), ..Inputs::default() });
        let back = |v: [f64; 3]| rh.transpose() * v3(v);
        let scale_f = largest(a.iter().map(|(_, o)| v3(o.root_force).norm()));
        let scale_m = largest(a.iter().map(|(_, o)| v3(o.root_moment).norm()));
        let (mut dx, mut df, mut dm, mut dw, mut dpsi, mut dh) = (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64);
        for ((_, oa), (_, ob)) in a.iter().zip(&b) {
            dx = dx.max((back(ob.tip) - v3(oa.tip)).norm());
            df = df.max((back(ob.root_force) - v3(oa.root_force)).norm());
            dm = dm.max((back(ob.root_moment) - v3(oa.root_moment)).norm());
            dw = dw.max((ob.rotor_speed - oa.rotor_speed).abs());
            dpsi = dpsi.max((ob.rotor_azimuth - oa.rotor_azimuth).abs());
            dh = dh.max((ob.angular_momentum - oa.angular_momentum).abs() / oa.angular_momentum.abs().max(1.0));
            assert!((ob.tip_flap - oa.tip_flap).abs() < 1e-8 * 44.8 && (ob.tip_edge - oa.tip_edge).abs() < 1e-8 * 44.8, "{name}: tip flap/edge");
            assert!((ob.inertia_x1 / oa.inertia_x1 - 1.0).abs() < 1e-9, "{name}: inertia_x1");
            assert!((ob.external_work - oa.external_work).abs() <= 1e-8 * oa.external_work.abs().max(1.0), "{name}: work {} against {}", ob.external_work, oa.external_work);
        }
        let end = &a.last().unwrap().1;
        eprintln!(
            "{name}: turned against fixed over 10 s: tip {dx:.1e} m, root force {:.1e}, moment {:.1e} (relative), speed {dw:.1e} rad/s (ω = {:.4}), azimuth {dpsi:.1e} rad, H1 {dh:.1e}",
            df / scale_f,
            dm / scale_m,
            end.rotor_speed
        );
        assert!(dx < 1e-8 * 44.8, "{name}: tip differs by {dx} m");
        assert!(df < 1e-7 * scale_f && dm < 1e-7 * scale_m, "{name}: root loads differ by {df} N, {dm} N m");
        assert!(dw < 1e-8 && dpsi < 1e-8 && dh < 1e-8, "{name}: rotor speed {dw}, azimuth {dpsi}, H1 {dh}");
        // Gravity really loads the blade differently from the unturned scene (the test would see a
        // rotation left out): the 1P moment of the weight about the turned axis.
        assert!(scale_m > 1e5, "{name}: root moment only {scale_m} N m");
    }
}

/// A velocity ramp from 0 to v over [0, t_ramp] with zero acceleration at both ends, then constant:
/// the hub position.
fn ramped(v: Vector3<f64>, t_ramp: f64, t: f64) -> Vector3<f64> {
    use std::f64::consts::PI;
    if t <= t_ramp {
        v * (t * t / (2.0 * t_ramp) - t_ramp / (4.0 * PI * PI) * (1.0 - (2.0 * PI * t / t_ramp).cos()))
    } else {
        v * (t - 0.5 * t_ramp)
    }
}

#[test]
fn a_hub_at_constant_velocity_gives_the_fixed_hubs_blade() {
    // Damped blade (10 % at 4.65 rad/s): the ramp's transient decays as exp(−0.5 t); compared over
    // 25-30 s. Clamped, under a constant force, moving in all three directions; and the spinning,
    // loaded Section 5 hinge moving along its axis x̄1 (a translation across it would exert a moment
    // about the hinge during the ramp and change the rotor speed for good).
    let damped = |c: SceneConfig| SceneConfig { damping_ratio: 0.1, damping_omega: 4.65, ..c };
    let cases = [
        ("clamped", damped(SceneConfig { root_joint: RootJoint::Clamped, scene_load: false, ..SceneConfig::default() }), Vector3::new(0.6, -0.8, 0.4), [1.0e3, 3.0e3, 0.0]),
        ("Section 5 hinge", damped(SceneConfig::default()), Vector3::new(1.0, 0.0, 0.0), [0.0; 3]),
    ];
    for (name, cfg, v, f) in cases {
        let a = run(&cfg, 1500, 0.02, &|_| Inputs { f_ext: f, ..Inputs::default() });
        let b = run(&cfg, 1500, 0.02, &|t| Inputs { f_ext: f, hub_x: ramped(v, 2.0, t).into(), ..Inputs::default() });
        let late = |r: &[(Inputs, Outputs)]| r.iter().filter(|(_, o)| o.time >= 25.0 - 1e-9).map(|(i, o)| (v3(o.tip) - v3(i.hub_x), o.clone())).collect::<Vec<_>>();
        let (la, lb) = (late(&a), late(&b));
        let defl = largest(la.iter().map(|(x, _)| (x - Vector3::new(0.0, 0.0, 44.8)).norm()));
        let fs = largest(la.iter().map(|(_, o)| v3(o.root_force).norm()));
        let ms = largest(la.iter().map(|(_, o)| v3(o.root_moment).norm()));
        let (mut dx, mut df, mut dm, mut dw) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        for ((xa, oa), (xb, ob)) in la.iter().zip(&lb) {
            dx = dx.max((xb - xa).norm());
            df = df.max((v3(ob.root_force) - v3(oa.root_force)).norm());
            dm = dm.max((v3(ob.root_moment) - v3(oa.root_moment)).norm());
            dw = dw.max((ob.rotor_speed - oa.rotor_speed).abs());
        }
        let moved = v3(b.last().unwrap().0.hub_x).norm();
        eprintln!(
            "{name}: hub moved {moved:.1} m; over 25-30 s tip relative to the hub differs by {:.1e} of the deflection ({defl:.3} m), root force by {:.1e}, moment by {:.1e}, rotor speed by {dw:.1e} rad/s",
            dx / defl,
            df / fs,
            dm / ms
        );
        assert!(moved > 20.0, "{name}: the hub moved only {moved} m");
        assert!(dx < 1e-4 * defl, "{name}: deflection differs by {dx} m of {defl} m");
        assert!(df < 1e-4 * fs && dm < 1e-4 * ms, "{name}: root loads differ by {df} N, {dm} N m");
        assert!(dw < 1e-6, "{name}: rotor speed differs by {dw} rad/s");
    }
}

#[test]
fn a_slowly_shaken_hub_pushes_with_the_blade_mass_times_its_acceleration() {
    // Clamped, non-rotating, full FE, 10 % damping at 4.65 rad/s; hub x̄1 = A (1 − cos ωt), ω = 0.5 rad/s
    // (a tenth of the first flap frequency). From t = 20 s (start transient below 1e-4) to 60 s, the
    // root force along x̄1 is fitted as c cos ωt + d sin ωt + e and compared with the modal prediction
    // of the steady state for a = A ω² cos ωt.
    let (amp, w) = (2.0, 0.5);
    let (zeta, w_ref) = (0.1, 4.65);
    let cfg = SceneConfig { root_joint: RootJoint::Clamped, scene_load: false, damping_ratio: zeta, damping_omega: w_ref, ..SceneConfig::full_fe() };
    let r = run(&cfg, 3000, 0.02, &|t| Inputs { hub_x: [amp * (1.0 - (w * t).cos()), 0.0, 0.0], ..Inputs::default() });

    // Prediction: F = −a (m + Σ_k Γ_k² ω² / (ω_k² − ω² + i 2 ζ_k ω_k ω)), Γ_k = φ_kᵀ M ι, ι the rigid
    // translation along x̄1, φ_k M-orthonormal constrained modes, ζ_k = ζ ω_k / ω_ref (stiffness-
    // proportional damping); F is the force the blade exerts on the hub.
    let scene = Scene::new(&cfg).unwrap();
    let model = &scene.system().model;
    let (_, mass) = flexblade::analysis::eq56_matrices(model, 0.0, false);
    let n = model.n_dof();
    let iota = faer::Mat::<f64>::from_fn(n, 1, |i, _| if i % 6 == 0 { 1.0 } else { 0.0 });
    let m_total = (iota.transpose() * &mass * &iota)[(0, 0)];
    let blade_mass: f64 = model.bodies.iter().map(|b| b.mass_total).sum();
    assert!((m_total / blade_mass - 1.0).abs() < 1e-9, "ιᵀ M ι = {m_total} against the blade's {blade_mass} kg");
    let (freqs, modes) = scene.fixed_base_modes(0.0).unwrap();
    let gam = modes.transpose() * &mass * &iota;
    let (mut re, mut im) = (m_total, 0.0);
    for (k, wk) in freqs.iter().enumerate() {
        let ck = 2.0 * zeta * wk / w_ref * wk * w;
        let den = (wk * wk - w * w).powi(2) + ck * ck;
        re += gam[(k, 0)].powi(2) * w * w * (wk * wk - w * w) / den;
        im -= gam[(k, 0)].powi(2) * w * w * ck / den;
    }
    // −a (re + i im) with a = Re(A ω² e^{iωt}): c = −A ω² re, d = A ω² im. Newmark with γ = ½ + α
    // (α = 0.08) responds as if a lagged by (γ − ½) Δt, its first-order error: a phase ω (γ − ½) Δt
    // = 8e-4 rad, which turns that fraction of c into quadrature.
    let lag = w * cfg.alpha * cfg.dt;
    let (c_want, d_want) = (-amp * w * w * re, amp * w * w * im - amp * w * w * re * lag);

    let pts: Vec<(f64, f64)> = r.iter().filter(|(_, o)| o.time >= 20.0 - 1e-9).map(|(_, o)| (o.time, o.root_force[0])).collect();
    let mut ata = Matrix3::zeros();
    let mut atb = Vector3::zeros();
    for (t, f) in &pts {
        let row = Vector3::new((w * t).cos(), (w * t).sin(), 1.0);
        ata += row * row.transpose();
        atb += row * *f;
    }
    let c = ata.lu().solve(&atb).unwrap();
    let rigid = -amp * w * w * m_total;
    eprintln!(
        "ω/ω1 = {:.4}; in phase: c = {:.6e} N against the modal {c_want:.6e} ({:+.2e}) and the rigid m A ω² {rigid:.6e} ({:+.2e}); quadrature d = {:.3e} N against {d_want:.3e}; mean {:.2e} N",
        w / freqs[0],
        c[0],
        c[0] / c_want - 1.0,
        c[0] / rigid - 1.0,
        c[1],
        c[2]
    );
    assert!((c[0] / c_want - 1.0).abs() < 5e-4, "in-phase root force {} against {c_want}", c[0]);
    // The modes' share is larger than the tolerance, so the test sees the blade's flexibility.
    assert!((c_want / rigid - 1.0).abs() > 4.0 * 5e-4, "dynamic amplification too small to test: {}", c_want / rigid);
    assert!((c[1] - d_want).abs() < 5e-5 * c_want.abs(), "quadrature {} against {d_want}", c[1]);
}

#[test]
fn non_finite_hub_inputs_and_a_turned_hub_with_hub_inertia_are_rejected() {
    let mut scene = Scene::new(&SceneConfig::default()).unwrap();
    for (k, name) in ["hub.x1", "hub.x2", "hub.x3", "hub.theta1", "hub.theta2", "hub.theta3"].iter().enumerate() {
        for bad in [f64::NAN, f64::INFINITY] {
            let mut i = Inputs::default();
            if k < 3 {
                i.hub_x[k] = bad;
            } else {
                i.hub_theta[k - 3] = bad;
            }
            let e = scene.advance(0.02, &i).unwrap_err().to_string();
            assert!(e.contains(name) && e.contains("not finite"), "{e}");
        }
    }
    assert_eq!(scene.time(), 0.0);
    let mut scene = Scene::new(&SceneConfig { hub_inertia: 1e6, ..SceneConfig::default() }).unwrap();
    let e = scene.advance(0.02, &Inputs { hub_theta: [0.0, 0.1, 0.0], ..Inputs::default() }).unwrap_err().to_string();
    assert!(e.contains("hub.theta2") && e.contains("hub_inertia"), "{e}");
    // A translated hub is fine with a hub inertia.
    scene.advance(0.02, &Inputs { hub_x: [0.0, 0.0, 1e-4], ..Inputs::default() }).unwrap();
}
