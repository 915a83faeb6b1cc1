//! `aero` (the BEM kernel of the turbine master): its root against the blade-element momentum balance it
//! stands for, the polar lookup, the refusals of bad input, and the station loads' invariance under a
//! turn of the whole rotor about its axis. (`tests/test_aero.py` holds it to the vectorized numpy
//! implementation, and that to CCBlade.)

use std::f64::consts::PI;

use flexblade::aero::Rotor;
use flexblade::aero::bem::{self, Inflow};
use flexblade::aero::stations::{Air, MOTION, StationLoads};
use flexblade::frame::rodrigues;
use nalgebra::{Matrix3, Vector3};

const STEP: f64 = 0.01;
const R_HUB: f64 = 1.5;
const R_TIP: f64 = 63.0;

/// A smooth polar over [−π, π): thin-airfoil lift near zero, a drag rising with α, a small moment.
fn table(stations: usize) -> Vec<f64> {
    let rows = (2.0 * PI / STEP) as usize + 2;
    let mut t = Vec::with_capacity(3 * rows * stations);
    for _ in 0..stations {
        for k in 0..rows {
            let a = -PI + k as f64 * STEP;
            t.extend_from_slice(&[PI * (2.0 * a).sin(), 0.008 + 1.2 * a.sin().powi(2), -0.05 * a.sin()]);
        }
    }
    t
}

fn rotor() -> Rotor {
    let r: Vec<f64> = (0..12).map(|i| 4.0 + 5.0 * i as f64).collect();
    let chord: Vec<f64> = r.iter().map(|r| 4.5 - 0.05 * r).collect();
    let twist: Vec<f64> = r.iter().map(|r| 0.2 * (1.0 - r / R_TIP)).collect();
    let ac: Vec<f64> = r.iter().flat_map(|r| [0.01 * r, -0.2]).collect();
    Rotor::new(&r, &chord, &twist, Some(&ac), R_HUB, R_TIP, 3.0, 1.225, -PI, STEP, &table(r.len())).unwrap()
}

/// Prandtl's tip and hub loss, written out: (2/π)² acos(e^{−B(R−r)/(2r sinφ)}) acos(e^{−B(r−R_hub)/(2 R_hub sinφ)}).
fn prandtl(r: f64, phi: f64) -> f64 {
    let s = phi.sin().abs();
    (2.0 / PI).powi(2) * (-1.5 * (R_TIP - r) / (r * s)).exp().acos() * (-1.5 * (r - R_HUB) / (R_HUB * s)).exp().acos()
}

/// At the root, blade element and momentum agree, per unit length of the B blades: the thrust
/// B c q c_n = 4π r ρ V_x² a (1 − a) F and the in-plane force B c q c_t = 4π r ρ V_x V_y (1 − a) a' F,
/// with W from the velocity triangle, W sin φ = V_x (1 − a), W cos φ = V_y (1 + a'); to 1e-9.
#[test]
fn the_root_balances_blade_element_and_momentum() {
    let rotor = rotor();
    let mut checked = 0;
    for (i, &r) in rotor.r.iter().enumerate() {
        for (vx, omega) in [(8.0, 1.0), (11.4, 1.27), (18.0, 1.27), (5.0, 1.1)] {
            let s = Inflow { vx, vy: omega * r, theta: rotor.twist[i] };
            for guess in [None, Some(0.3)] {
                let (st, _) = bem::solve(&s, &rotor.losses[i], &rotor.polar(i), rotor.chord[i], rotor.rho, guess);
                let f = prandtl(r, st.phi);
                let rho = rotor.rho;
                assert!((st.w * st.phi.sin() - vx * (1.0 - st.a)).abs() <= 1e-9 * st.w, "station {i}: {st:?}");
                assert!((st.w * st.phi.cos() - s.vy * (1.0 + st.ap)).abs() <= 1e-9 * st.w, "station {i}: {st:?}");
                if st.a > 0.4 {
                    continue; // Buhl's correction replaces momentum theory there
                }
                let thrust = 4.0 * PI * r * rho * vx * vx * st.a * (1.0 - st.a) * f;
                let inplane = 4.0 * PI * r * rho * vx * s.vy * (1.0 - st.a) * st.ap * f;
                assert!((3.0 * st.np - thrust).abs() <= 1e-9 * thrust.abs(), "station {i}: {} against {thrust}", 3.0 * st.np);
                assert!((3.0 * st.tp - inplane).abs() <= 1e-9 * inplane.abs(), "station {i}: {} against {inplane}", 3.0 * st.tp);
                assert!((st.alpha - (st.phi - s.theta)).abs() < 1e-15);
                checked += 1;
            }
        }
    }
    assert!(checked >= 60, "{checked} momentum-region cases");
}

/// The polar lookup reads the table linearly and wraps α by 2π.
#[test]
fn the_polar_lookup_interpolates_and_wraps() {
    let rotor = rotor();
    let p = rotor.polar(3);
    for a in [-3.0, -0.4, 0.0, 0.123, 1.7, 3.1] {
        let want = PI * (2.0f64 * a).sin();
        let got = p.at(a)[0];
        // Linear interpolation of a sine sampled every 0.01: error ≤ h²/8 max|f''| = 1.6e-4.
        assert!((got - want).abs() <= 1.6e-4, "{a}: {got} against {want}");
        let wrapped = p.at(a + 2.0 * PI)[0];
        assert!((wrapped - got).abs() <= 1e-9, "{a}: {wrapped} against {got}");
    }
}

#[test]
fn bad_rotors_and_inflows_are_refused_with_the_reason() {
    let r = [4.0, 10.0, 20.0];
    let (c, tw) = ([3.0, 2.5, 2.0], [0.0; 3]);
    let t = table(3);
    let new = |r: &[f64], c: &[f64], t: &[f64]| Rotor::new(r, c, &tw[..r.len()], None, R_HUB, R_TIP, 3.0, 1.225, -PI, STEP, t).err().unwrap_or_default();
    assert!(new(&[4.0, 3.0, 20.0], &c, &t).contains("station 2: r = 3 m must increase"), "{}", new(&[4.0, 3.0, 20.0], &c, &t));
    assert!(new(&[4.0, 10.0, 70.0], &c, &t).contains("station 3: r = 70 m"));
    assert!(new(&r, &[3.0, 0.0, 2.0], &t).contains("station 2: chord = 0 m must be > 0"));
    assert!(new(&r, &c, &t[..t.len() - 1]).contains("polar table of"));
    let mut nan = t.clone();
    nan[7] = f64::NAN;
    assert!(new(&r, &c, &nan).contains("polar table entry 7 is NaN"));
    let rotor = rotor();
    let n = rotor.len();
    let mut inflow = vec![Inflow { vx: 10.0, vy: 20.0, theta: 0.1 }; 2 * n];
    inflow[n + 4].vy = f64::INFINITY;
    let mut out = vec![Default::default(); 2 * n];
    assert_eq!(rotor.solve(&inflow, None, &mut out).unwrap_err(), "blade 2 station 5: inflow Vx = 10, Vy = inf, theta = 0.1");
    assert!(rotor.solve(&inflow[..n + 1], None, &mut out[..n + 1]).unwrap_err().contains("inflows for 12 stations"));
}

/// One station's motion row: x, v, dcm (= Rᵀ, row-major), ω.
fn row(x: Vector3<f64>, v: Vector3<f64>, r: Matrix3<f64>, w: Vector3<f64>) -> [f64; MOTION] {
    let mut m = [0.0; MOTION];
    m[0..3].copy_from_slice(x.as_slice());
    m[3..6].copy_from_slice(v.as_slice());
    let dcm = r.transpose();
    for i in 0..3 {
        for j in 0..3 {
            m[6 + 3 * i + j] = dcm[(i, j)];
        }
    }
    m[15..18].copy_from_slice(w.as_slice());
    m
}

/// Turning the whole rotor (positions about the hub, velocities, frames and angular velocities) about
/// its axis changes nothing in the stations' own frames in uniform wind: the blade-frame loads and the
/// inflow stay, to 1e-9 of the largest; and the rigid-motion option gives what the stations' own
/// velocities give when those are the rigid rotation.
#[test]
fn station_loads_turn_with_the_rotor() {
    let rotor = rotor();
    let n = rotor.len();
    let hub = Vector3::new(0.0, 0.0, 90.0);
    let axis = Vector3::x();
    let omega = 1.2;
    let motion = |turn: f64, rigid: bool| -> Vec<f64> {
        let q = rodrigues(&(turn * axis));
        let mut m = Vec::new();
        for b in 0..3 {
            let base = rodrigues(&((2.0 * PI * b as f64 / 3.0 + 0.3) * axis)) * rodrigues(&Vector3::new(0.0, -0.04, 0.0));
            for (i, &r) in rotor.r.iter().enumerate() {
                let bend = rodrigues(&Vector3::new(0.01 * i as f64, -0.02, 0.003 * i as f64));
                let x = hub + base * Vector3::new(0.02 * r, -0.1, r);
                let spin = (omega * axis).cross(&(x - hub));
                let v = if rigid { spin } else { spin + base * Vector3::new(0.5, -0.2, 0.0) };
                let w = omega * axis + base * Vector3::new(0.0, 0.1, 0.0);
                m.extend(row(hub + q * (x - hub), q * v, q * base * bend, q * w));
            }
        }
        m
    };
    let air = Air { u_hub: 11.0, shear: 0.0, hub_height: 90.0, axis, omega, rigid_motion: false, ac_transfer: true };
    let solve = |m: &[f64], air: &Air| {
        let mut out = vec![StationLoads::default(); 3 * n];
        rotor.station_loads(m, air, None, &mut out).unwrap();
        out
    };
    let base = solve(&motion(0.0, false), &air);
    let scale = base.iter().map(|s| s.f_blade.norm().max(s.m_blade.norm())).fold(0.0, f64::max);
    let turned = solve(&motion(0.7, false), &air);
    for (j, (a, b)) in base.iter().zip(&turned).enumerate() {
        assert!((a.f_blade - b.f_blade).norm() <= 1e-9 * scale && (a.m_blade - b.m_blade).norm() <= 1e-9 * scale, "station {j}");
        assert!(a.inflow.iter().zip(&b.inflow).all(|(p, q)| (p - q).abs() <= 1e-9 * 100.0), "station {j}");
    }
    let own = solve(&motion(0.0, true), &air);
    let rigid = solve(&motion(0.0, false), &Air { rigid_motion: true, ..air });
    for (a, b) in own.iter().zip(&rigid) {
        assert!((a.f_blade - b.f_blade).norm() <= 1e-9 * scale && (a.m_blade - b.m_blade).norm() <= 1e-9 * scale);
    }
}
