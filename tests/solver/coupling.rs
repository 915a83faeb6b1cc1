//! The aeroelastic coupling interface (issue 19): station motion (`Outputs::stations`), station
//! moments, blade-frame (follower) loads and precone, each against something independent: rigid-body
//! kinematics, finite differences of the outputs, the power of the loads, beam theory, the
//! follower-load elastica and the linear rotating-beam solution of the coned blade.

use flexblade::beam::UniformBlade;
use flexblade::frame::{rodrigues, spurrier};
use flexblade::scene::{BladeSource, Inputs, Integrator, Reduction, RootJoint, Scene, SceneConfig, StationLoadFrame};
use nalgebra::{Matrix3, Vector3};

fn rot(x: f64, y: f64, z: f64) -> Matrix3<f64> {
    rodrigues(&Vector3::new(x, y, z))
}

/// R = dcmᵀ of a station output.
fn orientation(dcm: &[[f64; 3]; 3]) -> Matrix3<f64> {
    Matrix3::from_fn(|i, j| dcm[j][i])
}

/// A 10 m uniform blade, μ = 100 kg/m, E I flap `ei` (u1), edge 10 `ei`, G J `gj`.
fn uniform(ei: f64, gj: f64) -> UniformBlade {
    let e = 1e10;
    UniformBlade { length: 10.0, area: 0.1, i1: 10.0 * ei / e, i2: ei / e, k: gj / (e / 2.6), twist: 0.0, e, g: e / 2.6, rho: 1000.0 }
}

/// Rigid spin: the blade 1e4 times stiffer than `uniform(1e7, 1e6)` on the driven root at Ω = 2 rad/s,
/// hub radius 1.5 m, precone 0 and −0.1 rad, pitch 0 and 0.3 rad, default model: the stations lie on
/// the coned axis, x = R_x1(ψ) R_x2(β) (0, 0, h + r), move at Ω ē1 × x and are oriented as
/// R_x1(ψ) R_x2(β) R_x3(pitch), within 1e-6 (positions and velocities relative, orientations in
/// rad) from 1 s to 3 s, and turn at Ω ē1 within 1e-5 relative: the stiff blade's first modes, near
/// 3500 rad/s, ring at ~1e-9 rad after the start, which the rate multiplies by their frequency.
/// (Static centrifugal bending of the coned stiff blade: ~1e-8 of the radius. The first second is
/// left out: the blade starts unstretched, and its axial mode, near 5e4 rad/s, rings at 5e-3 m/s
/// after the first 0.1 s, decaying by Newmark's numerical damping to 2e-8 m/s at 1 s.)
#[test]
fn rigid_spin_station_kinematics() {
    let omega = 2.0;
    let (h, radii) = (1.5, [2.5, 6.0, 10.0]);
    for precone in [0.0, -0.1] {
        for pitch in [0.0, 0.3] {
            for reduction in [Reduction::FixedFixed, Reduction::Full] {
                let cfg = SceneConfig {
                    blade: BladeSource::Uniform(UniformBlade { e: 1e14, g: 1e14 / 2.6, ..uniform(1e7, 1e6) }),
                    root_joint: RootJoint::PrescribedSpeed,
                    rotor_speed0: omega,
                    hub_radius: h,
                    precone,
                    scene_load: false,
                    load_stations: "2.5, 6, 10".into(),
                    load_radius: 10.0,
                    elements: 5,
                    dt: 0.01,
                    reduction,
                    ..SceneConfig::default()
                };
                let mut s = Scene::new(&cfg).unwrap();
                let inputs = Inputs { rotor_speed_in: omega, pitch, ..Inputs::default() };
                s.set_initial_inputs(&inputs).unwrap();
                let (mut wx, mut wv, mut wr, mut ww): (f64, f64, f64, f64) = (0.0, 0.0, 0.0, 0.0);
                for k in 1..=30 {
                    s.advance(0.1, &inputs).unwrap();
                    if k <= 10 {
                        continue;
                    }
                    let psi = omega * 0.1 * k as f64;
                    let o = s.outputs();
                    assert_eq!(o.stations.len(), 3);
                    for (st, r) in o.stations.iter().zip(radii) {
                        let x_ref = rot(psi, 0.0, 0.0) * rot(0.0, precone, 0.0) * Vector3::new(0.0, 0.0, h + r);
                        let v_ref = Vector3::new(omega, 0.0, 0.0).cross(&x_ref);
                        let r_ref = rot(psi, 0.0, 0.0) * rot(0.0, precone, 0.0) * rot(0.0, 0.0, pitch);
                        wx = wx.max((Vector3::from(st.x) - x_ref).norm() / x_ref.norm());
                        wv = wv.max((Vector3::from(st.v) - v_ref).norm() / v_ref.norm());
                        wr = wr.max(spurrier(&(r_ref.transpose() * orientation(&st.dcm))).norm());
                        ww = ww.max((Vector3::from(st.omega) - Vector3::new(omega, 0.0, 0.0)).norm() / omega);
                    }
                }
                eprintln!("precone {precone}, pitch {pitch}, {reduction:?}: position {wx:.1e}, velocity {wv:.1e}, orientation {wr:.1e} rad, angular velocity {ww:.1e}");
                assert!(wx < 1e-6 && wv < 1e-6 && wr < 1e-6, "precone {precone}, pitch {pitch}, {reduction:?}: position {wx:e}, velocity {wv:e}, orientation {wr:e}");
                assert!(ww < 1e-5, "precone {precone}, pitch {pitch}, {reduction:?}: angular velocity {ww:e} off Ω");
            }
        }
    }
}

/// One sample of every station's motion.
#[derive(Clone)]
struct Sample {
    x: Vec<Vector3<f64>>,
    v: Vec<Vector3<f64>>,
    r: Vec<Matrix3<f64>>,
    w: Vec<Vector3<f64>>,
}

fn sample(s: &Scene) -> Sample {
    let st = s.outputs().stations;
    Sample {
        x: st.iter().map(|p| Vector3::from(p.x)).collect(),
        v: st.iter().map(|p| Vector3::from(p.v)).collect(),
        r: st.iter().map(|p| orientation(&p.dcm)).collect(),
        w: st.iter().map(|p| Vector3::from(p.omega)).collect(),
    }
}

/// Consistency on the vibrating, spinning Section 5 blade after 10 s (stations at 11.2, 22.4, 33.6 and
/// 44.8 m; generalized-α at ρ∞ = 0.8, Δt = 5e-4 s, second order, so that the integrator's own
/// position-velocity relation is far below what is measured): velocities against central differences
/// of the positions, angular velocities against vee((R(t+h) − R(t−h)) R(t)ᵀ) / 2h, for h = 0.01,
/// 0.005, 0.0025 s; the errors fall 4 ± 1 times per halving of h (the O(h²) of the differences).
/// (With h from 0.04 s the angular velocity's error fell by only 1.2-1.6 per halving for the reduced
/// model: its flap slope rings at a high modal frequency, which central differences that long do not
/// resolve; the error vector was along the station's x2.)
#[test]
fn station_rates_are_the_derivatives_of_the_station_motion() {
    let cfg = SceneConfig { load_stations: "11.2, 22.4, 33.6, 44.8".into(), integrator: Integrator::GeneralizedAlpha, rho_inf: 0.8, dt: 5e-4, ..SceneConfig::default() };
    let mut s = Scene::new(&cfg).unwrap();
    let step: f64 = 0.0025;
    for _ in 0..(9.99 / step).round() as usize {
        s.advance(step, &Inputs::default()).unwrap();
    }
    // Samples every 2.5 ms from 9.99 to 10.01 s.
    let mut samples = vec![sample(&s)];
    for _ in 0..8 {
        s.advance(step, &Inputs::default()).unwrap();
        samples.push(sample(&s));
    }
    let mid = &samples[4];
    let (mut ev, mut ew) = (Vec::new(), Vec::new());
    for k in [4usize, 2, 1] {
        let h = k as f64 * step;
        let (a, b) = (&samples[4 + k], &samples[4 - k]);
        let mut e = (0.0f64, 0.0f64);
        for i in 0..mid.x.len() {
            let v = (a.x[i] - b.x[i]) / (2.0 * h);
            e.0 = e.0.max((v - mid.v[i]).norm());
            let d = (a.r[i] - b.r[i]) * mid.r[i].transpose() / (2.0 * h);
            let w = Vector3::new(d[(2, 1)] - d[(1, 2)], d[(0, 2)] - d[(2, 0)], d[(1, 0)] - d[(0, 1)]) * 0.5;
            e.1 = e.1.max((w - mid.w[i]).norm());
        }
        eprintln!("h = {h}: velocity error {:.3e} m/s (|v| {:.1}), angular velocity error {:.3e} rad/s (|ω| {:.3})", e.0, mid.v[3].norm(), e.1, mid.w[3].norm());
        ev.push(e.0);
        ew.push(e.1);
    }
    for (what, e) in [("velocity", &ev), ("angular velocity", &ew)] {
        for p in e.windows(2) {
            let ratio = p[0] / p[1];
            assert!((3.0..=5.0).contains(&ratio), "{what}: errors {e:?} do not fall 4 times per halving of h");
        }
    }
    // And small against the rates themselves: the O(h²) at h = 2.5 ms.
    assert!(ev[2] < 1e-4 * mid.v[3].norm() && ew[2] < 1e-4 * mid.w[3].norm(), "{ev:?} {ew:?}");
}

/// A clamped uniform blade (`uniform(1e6, 1e6)`) with stations at 5 and 10 m under constant loads, fixed
/// frame or blade frame, damped (ζ = 0.1 at 3.5 rad/s), one substep per communication step.
fn loaded(dt: f64, frame: StationLoadFrame) -> SceneConfig {
    SceneConfig {
        blade: BladeSource::Uniform(uniform(1e6, 1e6)),
        root_joint: RootJoint::Clamped,
        substructures: 2,
        elements: 5,
        scene_load: false,
        load_stations: "5, 10".into(),
        load_radius: 10.0,
        station_load_frame: frame,
        damping_ratio: 0.1,
        damping_omega: 3.5,
        dt,
        ..SceneConfig::default()
    }
}

/// The outputs' station motion is the one the step's power took (`State::station_motion`) where a
/// station is loaded, computed afresh elsewhere: on the spinning Section 5 blade with four stations,
/// two loaded (a blade-frame force and moment) and two not, the outputs after every step equal, bit
/// for bit, those of a scene given the same state through its state vector (which carries no such
/// motion), and the loaded stations' motion follows the loads as they change.
#[test]
fn the_outputs_station_motion_is_the_states_own() {
    let cfg = SceneConfig { load_stations: "11.2, 22.4, 33.6, 44.8".into(), station_load_frame: StationLoadFrame::Blade, ..SceneConfig::default() };
    let mut s = Scene::new(&cfg).unwrap();
    let mut fresh = Scene::new(&cfg).unwrap();
    let mut inputs = Inputs::default();
    for k in 0..200 {
        let a = (k as f64 * 0.05).sin();
        inputs.f_station[1] = [2e3 * a, -300.0, 0.0];
        inputs.m_station[3] = [0.0, 50.0 * a, -100.0];
        s.advance(cfg.dt, &inputs).unwrap();
        fresh.set_state_vector(&s.state_vector()).unwrap();
        let (got, want) = (s.outputs().stations, fresh.outputs().stations);
        assert!(got == want, "step {k}: station outputs {got:?} against {want:?}");
    }
    assert!(s.state().station_motion.iter().map(Option::is_some).eq([false, true, false, true]), "{:?}", s.state().station_motion);
}

/// Power: each step's increment of `work.external` equals ½ (P_n + P_{n+1}) Δt with P = Σ F·v + M·ω
/// from the station outputs (1e-12 relative), fixed-frame and blade-frame loads with moments; and,
/// with forces alone, Σ F·(x_{n+1} − x_n) approaches `work.external` as O(Δt²): about 4 times closer
/// per halving of Δt (3 to 5).
#[test]
fn station_loads_do_work_on_the_station_motion() {
    let (f, m) = ([[300.0, 200.0, -50.0], [800.0, -400.0, 100.0]], [[100.0, -250.0, 400.0], [-150.0, 300.0, 600.0]]);
    for frame in [StationLoadFrame::Fixed, StationLoadFrame::Blade] {
        let dt = 0.01;
        let mut s = Scene::new(&loaded(dt, frame)).unwrap();
        let mut inputs = Inputs::default();
        inputs.f_station[..2].copy_from_slice(&f);
        inputs.m_station[..2].copy_from_slice(&m);
        // The loads in fixed components at a state (for blade-frame loads, turned by the station's R).
        let fixed = |st: &flexblade::scene::StationOutput, l: [f64; 3]| -> Vector3<f64> {
            match frame {
                StationLoadFrame::Fixed => Vector3::from(l),
                StationLoadFrame::Blade => orientation(&st.dcm) * Vector3::from(l),
            }
        };
        let power = |o: &flexblade::Outputs| -> f64 { o.stations.iter().enumerate().map(|(i, st)| fixed(st, f[i]).dot(&Vector3::from(st.v)) + fixed(st, m[i]).dot(&Vector3::from(st.omega))).sum() };
        s.set_initial_inputs(&inputs).unwrap();
        let mut prev = s.outputs();
        let mut worst: f64 = 0.0;
        for _ in 0..200 {
            s.advance(dt, &inputs).unwrap();
            let o = s.outputs();
            let dw = o.external_work - prev.external_work;
            let want = 0.5 * (power(&prev) + power(&o)) * dt;
            worst = worst.max((dw - want).abs() / want.abs().max(1e-3 * o.external_work.abs()));
            prev = o;
        }
        eprintln!("{frame:?}: work increment against the trapezoid of F·v + M·ω: {worst:.1e} relative");
        assert!(worst < 1e-12, "{frame:?}: {worst:e}");
    }
    // Forces alone: Σ F·Δx against work.external over 2 s.
    let mut errors = Vec::new();
    for dt in [0.02, 0.01, 0.005] {
        let mut s = Scene::new(&loaded(dt, StationLoadFrame::Fixed)).unwrap();
        let mut inputs = Inputs::default();
        inputs.f_station[..2].copy_from_slice(&f);
        s.set_initial_inputs(&inputs).unwrap();
        let mut x = s.outputs().stations;
        let mut sum = 0.0;
        for _ in 0..(2.0 / dt).round() as usize {
            s.advance(dt, &inputs).unwrap();
            let y = s.outputs().stations;
            sum += (0..2).map(|i| Vector3::from(f[i]).dot(&(Vector3::from(y[i].x) - Vector3::from(x[i].x)))).sum::<f64>();
            x = y;
        }
        let w = s.outputs().external_work;
        eprintln!("dt = {dt}: work.external {w:.6e} J, sum of F·Δx {sum:.6e} J, difference {:.2e}", w - sum);
        errors.push((w - sum).abs());
    }
    for p in errors.windows(2) {
        assert!((3.0..=5.0).contains(&(p[0] / p[1])), "Σ F·Δx does not approach work.external as Δt²: {errors:?}");
    }
}

/// Runs the clamped uniform blade `blade` on `nb` substructures to rest under tip station loads
/// ramped over 3 s (half cosine) and held 4 s, ζ = 0.5 at the first flap frequency; returns the
/// final outputs and the most Newton iterations of a step.
fn static_tip(blade: UniformBlade, nb: usize, frame: StationLoadFrame, f: [f64; 3], m: [f64; 3], reuse: bool) -> (flexblade::Outputs, usize) {
    let (l, ei) = (blade.length, blade.e * blade.i2);
    let omega1 = 1.875_104_07f64.powi(2) / (l * l) * (ei / (blade.rho * blade.area)).sqrt();
    let cfg = SceneConfig {
        blade: BladeSource::Uniform(blade),
        root_joint: RootJoint::Clamped,
        substructures: nb,
        elements: 16 / nb,
        scene_load: false,
        load_stations: format!("{l}"),
        load_radius: l,
        station_load_frame: frame,
        damping_ratio: 0.5,
        damping_omega: omega1,
        dt: 0.02,
        reuse_factorization: reuse,
        ..SceneConfig::full_fe()
    };
    let mut s = Scene::new(&cfg).unwrap();
    let mut iters = 0;
    for k in 1..=350 {
        let t = k as f64 * 0.02;
        let ramp = if t < 3.0 { 0.5 * (1.0 - (std::f64::consts::PI * t / 3.0).cos()) } else { 1.0 };
        let mut inputs = Inputs::default();
        inputs.f_station[0] = f.map(|v| v * ramp);
        inputs.m_station[0] = m.map(|v| v * ramp);
        s.advance(0.02, &inputs).unwrap_or_else(|e| panic!("{nb} substructures, {frame:?}, t = {t}: {e}"));
        iters = iters.max(s.outputs().newton_iterations);
    }
    (s.outputs(), iters)
}

/// Static moments on the clamped uniform blade against beam theory within 0.5 %: a torque about the
/// blade axis (tip twist M L / G J, read from `station.dcm`); a flap moment (tip rotation M L / E I,
/// deflection M L² / 2 E I); a tip moment with M L / E I = 1 on the exact circular arc of radius
/// E I / M (8 substructures: the frames carry the rotation), fixed and blade-frame components alike.
#[test]
fn station_moments_bend_and_twist_as_beam_theory() {
    let (ei, gj) = (1e6, 1e6);
    let l = 10.0;
    let b = uniform(ei, gj);
    // Torque 1 kN m: twist 0.01 rad.
    let (o, _) = static_tip(b, 2, StationLoadFrame::Fixed, [0.0; 3], [0.0, 0.0, 1e3], true);
    let r = orientation(&o.stations[0].dcm);
    let twist = r[(1, 0)].atan2(r[(0, 0)]);
    assert!((twist / (1e3 * l / gj) - 1.0).abs() < 5e-3, "tip twist {twist} against {}", 1e3 * l / gj);
    // Flap moment 1 kN m about x2: rotation 0.01 rad, deflection 0.05 m along x1.
    let (o, _) = static_tip(b, 2, StationLoadFrame::Fixed, [0.0; 3], [0.0, 1e3, 0.0], true);
    let r = orientation(&o.stations[0].dcm);
    let (rotation, deflection) = (r[(0, 2)].atan2(r[(2, 2)]), o.stations[0].x[0]);
    assert!((rotation / (1e3 * l / ei) - 1.0).abs() < 5e-3, "tip rotation {rotation}");
    assert!((deflection / (1e3 * l * l / (2.0 * ei)) - 1.0).abs() < 5e-3, "tip deflection {deflection}");
    // M L / E I = 1: the arc of radius ρ = L, tip at (ρ (1 − cos 1), 0, ρ sin 1), turned by 1 rad.
    for frame in [StationLoadFrame::Fixed, StationLoadFrame::Blade] {
        let (o, _) = static_tip(b, 8, frame, [0.0; 3], [0.0, ei / l, 0.0], true);
        let st = &o.stations[0];
        let want = Vector3::new(l * (1.0 - 1f64.cos()), 0.0, l * 1f64.sin());
        let err = (Vector3::from(st.x) - want).norm() / l;
        let r = orientation(&st.dcm);
        let rotation = r[(0, 2)].atan2(r[(2, 2)]);
        eprintln!("{frame:?}: arc tip {:?} against {want:?} ({err:.1e} L), rotation {rotation:.5} rad", st.x);
        assert!(err < 5e-3 && (rotation - 1.0).abs() < 5e-3, "{frame:?}: tip {:?}, rotation {rotation}", st.x);
    }
}

/// The follower-load elastica: a tip force P normal to the tip section (it turns with it), on a unit
/// length, α = P L² / E I. With ψ = θ_tip − θ(s), E I θ'' = −P cos(θ_tip − θ) becomes ψ'' = α cos ψ
/// with ψ(1) = ψ'(1) = 0 at the free tip: an initial-value problem integrated from the tip to the
/// root (RK4, 4000 steps), where ψ(0) = θ_tip; then x' = sin θ, z' = cos θ. Returns (x, z, θ_tip).
fn follower_elastica(alpha: f64) -> (f64, f64, f64) {
    let n = 4000;
    let h = -1.0 / n as f64;
    // (ψ, ψ') first; x and z follow from the sampled ψ once θ_tip = ψ(0) is known.
    let f = |s: [f64; 2]| [s[1], alpha * s[0].cos()];
    let mut s = [0.0, 0.0];
    let mut psi = vec![0.0; n + 1];
    for k in (0..n).rev() {
        let k1 = f(s);
        let k2 = f(std::array::from_fn(|i| s[i] + 0.5 * h * k1[i]));
        let k3 = f(std::array::from_fn(|i| s[i] + 0.5 * h * k2[i]));
        let k4 = f(std::array::from_fn(|i| s[i] + h * k3[i]));
        s = std::array::from_fn(|i| s[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        psi[k] = s[0];
    }
    let tip = psi[0];
    // Simpson on the sampled θ = θ_tip − ψ.
    let (mut x, mut z) = (0.0, 0.0);
    for k in 0..=n {
        let w = if k == 0 || k == n { 1.0 } else if k % 2 == 1 { 4.0 } else { 2.0 };
        x += w * (tip - psi[k]).sin();
        z += w * (tip - psi[k]).cos();
    }
    (x / (3.0 * n as f64), z / (3.0 * n as f64), tip)
}

/// Follower loads: a tip force normal to the tip section at P L²/E I = 1 and 3 against the
/// follower-load elastica. As for the dead load (`large_deflection.rs`) the chord frames leave an
/// O((L / n)²) error: it must fall more than 3 times per doubling of the substructures (4, 8, 16;
/// measured at α = 3: 9.9e-3, 2.5e-3, 6.2e-4 L, ratios 4.0 and 4.1), and be within 1.5e-3 L (the
/// dead load's bound at 8 substructures) at 8 substructures for α = 1 and at 16 for α = 3, whose tip
/// turns by 1.4 rad (the dead load's at α = 3: 0.98 rad). With full Newton (no factorization reuse)
/// the follower runs need no more iterations per step than the dead-load runs, which they would
/// without the load stiffness in K̂.
#[test]
fn follower_tip_force_follows_the_follower_elastica() {
    let b = uniform(1e6, 1e6);
    let (l, ei) = (b.length, b.e * b.i2);
    for alpha in [1.0, 3.0] {
        let p = alpha * ei / (l * l);
        let (xe, ze, te) = follower_elastica(alpha);
        let mut errors = Vec::new();
        for nb in [4usize, 8, 16] {
            let (o, it_follow) = static_tip(b, nb, StationLoadFrame::Blade, [p, 0.0, 0.0], [0.0; 3], false);
            let (_, it_dead) = static_tip(b, nb, StationLoadFrame::Fixed, [p, 0.0, 0.0], [0.0; 3], false);
            let st = &o.stations[0];
            let err = ((st.x[0] / l - xe).powi(2) + (st.x[2] / l - ze).powi(2)).sqrt();
            let r = orientation(&st.dcm);
            eprintln!("α = {alpha}, {nb} substructures: tip ({:.5}, {:.5}) L against the follower elastica ({xe:.5}, {ze:.5}): {err:.1e} L; rotation {:.5} against {te:.5}; Newton iterations {it_follow} (dead load {it_dead})", st.x[0] / l, st.x[2] / l, r[(0, 2)].atan2(r[(2, 2)]));
            assert!(it_follow <= it_dead + 1, "α = {alpha}, {nb} substructures: follower loads need {it_follow} Newton iterations a step, dead loads {it_dead}");
            errors.push(err);
        }
        for w in errors.windows(2) {
            assert!(w[0] / w[1] > 3.0, "α = {alpha}: the error to the follower elastica falls too slowly with substructures: {errors:?}");
        }
        // 8 substructures for α = 1, 16 for α = 3.
        let at = if alpha < 2.0 { 1 } else { 2 };
        assert!(errors[at] < 1.5e-3, "α = {alpha}: tip errors {errors:?} L");
    }
}

/// Under a small tip force the follower-minus-dead difference in tip deflection and rotation scales
/// as P³ (8 ± 0.5 when P halves: the axial part P sin θ acts on the deflection ∝ P), and the
/// difference in the root force along the blade axis is P sin θ_tip within 1 % (4 ± 0.2 when P halves).
#[test]
fn follower_minus_dead_scales_as_the_cube_of_the_load() {
    let b = uniform(1e6, 1e6);
    let mut rows = Vec::new();
    for p in [2000.0, 1000.0] {
        let (d, _) = static_tip(b, 8, StationLoadFrame::Fixed, [p, 0.0, 0.0], [0.0; 3], true);
        let (f, _) = static_tip(b, 8, StationLoadFrame::Blade, [p, 0.0, 0.0], [0.0; 3], true);
        let rotation = |o: &flexblade::Outputs| {
            let r = orientation(&o.stations[0].dcm);
            r[(0, 2)].atan2(r[(2, 2)])
        };
        let dx = f.stations[0].x[0] - d.stations[0].x[0];
        let dth = rotation(&f) - rotation(&d);
        let df3 = f.root_force[2] - d.root_force[2];
        let want = -p * rotation(&f).sin();
        eprintln!("P = {p}: Δx1 {dx:.4e} m, Δθ {dth:.4e} rad, ΔF3 {df3:.4e} N against −P sin θ = {want:.4e}");
        assert!((df3 / want - 1.0).abs() < 1e-2, "P = {p}: root force difference {df3} against {want}");
        rows.push((dx, dth, df3));
    }
    let (a, b) = (rows[0], rows[1]);
    for (what, r) in [("deflection", a.0 / b.0), ("rotation", a.1 / b.1)] {
        assert!((r - 8.0).abs() <= 0.5, "{what}: follower-minus-dead ratio {r} for half the load");
    }
    assert!((a.2 / b.2 - 4.0).abs() <= 0.2, "root force difference ratio {}", a.2 / b.2);
}

/// The coned spinning blade of `rotating_frequencies.rs` (L = 31.623 m, μ = 100 kg/m, E I flap 1e8,
/// edge 1e9, G J 1e7; full FE, 2 × 10 elements) at Ω = 4 rad/s on the driven root, hub radius 1.5 m,
/// precone −0.03 rad, ζ = 0.3 at 5 rad/s. (At −0.1 rad the centrifugal pull bends the tip 1.86 m
/// towards the rotor plane, 6 % of L, and the geometric nonlinearity that the linear reference below
/// lacks is 0.6 % of it; at −0.03 rad it is 0.56 m.)
fn coned(reduction: Reduction) -> SceneConfig {
    let l = 31.623;
    SceneConfig {
        blade: BladeSource::Uniform(UniformBlade { length: l, area: 0.1, i1: 0.1, i2: 0.01, k: 1e7 / (1e10 / 2.6), twist: 0.0, e: 1e10, g: 1e10 / 2.6, rho: 1000.0 }),
        root_joint: RootJoint::PrescribedSpeed,
        rotor_speed0: 4.0,
        hub_radius: 1.5,
        precone: -0.03,
        scene_load: false,
        load_radius: l,
        load_stations: format!("{l}"),
        station_load_frame: StationLoadFrame::Blade,
        damping_ratio: 0.3,
        damping_omega: 5.0,
        dt: 0.01,
        reduction,
        modes_omega: Some(4.0),
        ..SceneConfig::default()
    }
}

/// Precone physics. The coned blade's steady flap deflection (tip along the root frame's x1, after
/// 15 s) against the linear solution (Ke + Kg + D) y = f of the same model in the coned frames at
/// rest relative to the spin, f the centrifugal load of the coned geometry (Eq. 13's frame terms at
/// y = 0; Kg at Ω² cos² β, D at ω = Ω (cos β, 0, sin β)), within 0.5 %; and its first flap frequency
/// (a damped-sinusoid fit over 12 s of the lightly damped ringing) against the modal analysis at Ω of
/// the coned model within 0.3 %, full FE and the default reduced model (modes built at Ω).
#[test]
fn coned_blade_bends_and_rings_as_the_linear_model() {
    use flexblade::analysis::{constraint_jacobian, eq56_matrices_at, null_space};
    for reduction in [Reduction::Full, Reduction::FixedFixed] {
        let cfg = coned(reduction);
        let mut s = Scene::new(&cfg).unwrap();
        // The linear reference from the scene at t = 0 (frames coned, spinning, z = 0).
        let (want, modal) = {
            let m = &s.system().model;
            let st = s.state();
            let n = m.n_dof();
            let w: Vec<Vector3<f64>> = st.frames.iter().map(|f| f.omega).collect();
            let (k, _) = eq56_matrices_at(m, &w, true);
            let mut f = faer::Mat::<f64>::zeros(n, 1);
            for (i, b) in m.bodies.iter().enumerate() {
                let fr = &st.frames[i];
                let mut fi = vec![0.0; b.n];
                b.add_inertial_load(&fr.ac_local(), &fr.omega, &Vector3::zeros(), &Vector3::zeros(), &mut fi);
                for (j, v) in fi.iter().enumerate() {
                    f[(m.offsets[i] + j, 0)] = *v;
                }
            }
            let z = null_space(&constraint_jacobian(m, &st.frames, &st.z, &st.hub_pose()));
            use faer::linalg::solvers::Solve;
            let q = (z.transpose() * &k * &z).partial_piv_lu().solve(&(z.transpose() * &f));
            let y = &z * &q;
            let last = m.bodies.len() - 1;
            let ys: Vec<f64> = (0..m.bodies[last].n).map(|j| y[(m.offsets[last] + j, 0)]).collect();
            let tip_u1 = m.bodies[last].node_b.value(0, &ys);
            let (freqs, shapes) = s.fixed_base_modes(4.0).unwrap();
            // The first mode that moves the tip mostly along x1 (flap).
            let modal = (0..freqs.len())
                .find(|&j| {
                    let col: Vec<f64> = (0..m.bodies[last].n).map(|i| shapes[(m.offsets[last] + i, j)]).collect();
                    let (u1, u2) = (m.bodies[last].node_b.value(0, &col), m.bodies[last].node_b.value(1, &col));
                    u1.abs() > 3.0 * u2.abs()
                })
                .map(|j| freqs[j])
                .unwrap();
            (tip_u1, modal)
        };
        let inputs = Inputs { rotor_speed_in: 4.0, ..Inputs::default() };
        for _ in 0..150 {
            s.advance(0.1, &inputs).unwrap();
        }
        let flap = s.outputs().tip_flap;
        eprintln!("{reduction:?}: steady tip flap {flap:.6e} m against the linear {want:.6e} m ({:+.2e})", flap / want - 1.0);
        assert!(want.abs() > 1e-3 && (flap / want - 1.0).abs() < 5e-3, "{reduction:?}: steady flap {flap} against {want}");
        // The free ringing about that steady state, lightly damped (ζ = 0.002, so that the damped
        // frequency is the natural one to 2e-6): started by the spin-up itself, since the blade starts
        // straight and the centrifugal pull of the coned geometry sets it swinging.
        let mut light = Scene::new(&SceneConfig { damping_ratio: 0.002, ..cfg.clone() }).unwrap();
        let mut y = Vec::new();
        for k in 1..=1220 {
            light.advance(0.01, &inputs).unwrap();
            if k > 20 {
                y.push(light.loads_and_motion().tip_flap);
            }
        }
        let fitted = super::rotating_frequencies::prony_frequencies(&y, 0.01, 10);
        let got = fitted.iter().copied().fold(f64::NAN, |b, x| if b.is_nan() || (x - modal).abs() < (b - modal).abs() { x } else { b });
        eprintln!("{reduction:?}: first flap {got:.5} rad/s against the modal analysis {modal:.5} ({:+.2e}); fitted {fitted:.4?}", got / modal - 1.0);
        assert!((got / modal - 1.0).abs() < 3e-3, "{reduction:?}: ringing at {got} against the modal {modal}");
    }
}

/// Bad input: a non-finite or unused station force or moment (down to the last station's smallest
/// number) is an error naming the input, and the state is left as it was; `precone` out of range is refused when the scene is built.
#[test]
fn bad_station_moments_and_precone_are_refused() {
    let mut s = Scene::new(&loaded(0.01, StationLoadFrame::Blade)).unwrap();
    s.advance(0.05, &Inputs::default()).unwrap();
    let before = s.state_vector();
    let cases = [(0usize, 2usize, f64::NAN, "not finite"), (1, 0, f64::INFINITY, "not finite"), (2, 1, 5.0, "load_stations gives 2"), (31, 2, -1e-300, "load_stations gives 2")];
    for (force, (i, c, v, why)) in [false, true].into_iter().flat_map(|f| cases.map(|case| (f, case))) {
        let mut inputs = Inputs::default();
        let (loads, name) = if force { (&mut inputs.f_station, "F_station") } else { (&mut inputs.m_station, "M_station") };
        loads[i][c] = v;
        let e = s.advance(0.01, &inputs).unwrap_err().to_string();
        assert!(e.contains(&format!("{name}[{}].x{}", i + 1, c + 1)) && e.contains(why), "{e}");
        assert_eq!(s.state_vector(), before, "the state changed after a refused step");
    }
    for p in [0.36, -0.5, f64::NAN] {
        let e = Scene::new(&SceneConfig { precone: p, ..loaded(0.01, StationLoadFrame::Fixed) }).unwrap_err().to_string();
        assert!(e.contains("precone"), "{p}: {e}");
    }
    assert!(flexblade::scene::StationLoadFrame::from_code(2).unwrap_err().to_string().contains("station_load_frame"));
}

/// Newton under follower loads: K̂ holds their load stiffness, so it is the exact tangent at the
/// step's start and the second increment is quadratic in the first. The solver keeps K̂ within a step
/// (modified Newton), so what shows it is the first contraction θ = e₂/e₁ of a step that raises a
/// settled follower force and moment (P L²/E I = 0.5, frames held) by δ: θ falls in proportion to δ,
/// 2 ± 0.3 times per halving of δ = 10, 5, 2.5 %, and is below 1e-3 at 10 % (measured 3.7e-4, 1.8e-4,
/// 8.4e-5). Without the load stiffness θ is |K̂⁻¹ K_L| whatever δ (0.035, 0.033, 0.032 measured with
/// it switched off).
#[test]
fn newton_under_follower_loads_has_the_exact_tangent() {
    let b = uniform(1e6, 1e6);
    let (l, ei) = (b.length, b.e * b.i2);
    let p = 0.5 * ei / (l * l);
    let cfg = SceneConfig {
        blade: BladeSource::Uniform(b),
        root_joint: RootJoint::Clamped,
        substructures: 2,
        elements: 8,
        scene_load: false,
        update_frames: false,
        load_stations: format!("{l}"),
        load_radius: l,
        station_load_frame: StationLoadFrame::Blade,
        damping_ratio: 0.9,
        damping_omega: 3.5,
        dt: 0.5,
        reuse_factorization: false,
        newton_tol: 1e-14,
        ..SceneConfig::full_fe()
    };
    let mut s = Scene::new(&cfg).unwrap();
    let mut inputs = Inputs::default();
    inputs.f_station[0] = [p, 0.0, 0.0];
    inputs.m_station[0] = [0.0, 0.3 * p * l, 0.0];
    for _ in 0..40 {
        s.advance(0.5, &inputs).unwrap();
    }
    let mut thetas = Vec::new();
    for delta in [0.1, 0.05, 0.025] {
        let mut t = s.clone();
        let mut raised = inputs;
        raised.f_station[0][0] *= 1.0 + delta;
        raised.m_station[0][1] *= 1.0 + delta;
        t.advance(0.5, &raised).unwrap();
        let e = &t.system().newton_increments;
        eprintln!("δ = {delta}: increments {:?}", e.iter().map(|v| format!("{v:.2e}")).collect::<Vec<_>>());
        thetas.push(e[1] / e[0]);
    }
    assert!(thetas[0] < 1e-3, "first contraction {thetas:?}");
    for w in thetas.windows(2) {
        assert!((w[0] / w[1] - 2.0).abs() <= 0.3, "the first contraction does not fall with the load increment: {thetas:?}");
    }
}
