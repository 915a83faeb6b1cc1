//! Unit tests of `src/station.rs`.

use flexblade::station::*;
use flexblade::frame::rodrigues;
use nalgebra::Vector3;

/// The stiffness against central differences of [f; Jᵀ m] in φ (1e-7 relative), both load
/// frames, small and large rotations.
#[test]
fn load_stiffness_against_differences() {
    let r = rodrigues(&Vector3::new(0.2, -0.4, 1.1));
    let (f, m) = (Vector3::new(120.0, -40.0, 75.0), Vector3::new(-30.0, 55.0, 12.0));
    for follower in [false, true] {
        for scale in [0.0, 0.02, 0.3, 1.2] {
            let phi = Vector3::new(0.5, 0.1, -0.7).normalize() * scale;
            let q = |p: &Vector3<f64>| {
                let (fl, ml) = frame_loads(&r, p, &f, &m, follower);
                point_force(p, &fl, &ml)
            };
            let k = load_stiffness(&phi, &frame_loads(&r, &phi, &f, &m, follower).0, &frame_loads(&r, &phi, &f, &m, follower).1, follower);
            let h = 1e-6;
            for c in 0..3 {
                let e = Vector3::ith(c, h);
                let (qp, qm) = (q(&(phi + e)), q(&(phi - e)));
                for row in 0..6 {
                    let num = (qp[row] - qm[row]) / (2.0 * h);
                    assert!((k[c][row] - num).abs() < 1e-7 * 150.0, "follower {follower}, |φ| = {scale}, ({row}, {c}): {} against {num}", k[c][row]);
                }
            }
        }
    }
}

/// The generalized force's power equals F·v + M·ω for a rotating point: with R* = exp(φ̃),
/// ω = J φ̇, Σ [f; Jᵀ m]·[u̇; φ̇] = f·u̇ + m·ω.
#[test]
fn generalized_force_does_the_work_of_the_moment() {
    let phi = Vector3::new(0.3, -0.2, 0.6);
    let phid = Vector3::new(1.0, 0.5, -0.8);
    let m = Vector3::new(3.0, -2.0, 7.0);
    let q = point_force(&phi, &Vector3::zeros(), &m);
    let p_gen = q[3] * phid[0] + q[4] * phid[1] + q[5] * phid[2];
    let w = flexblade::rotvec::left_jacobian_mul(&phi, &phid);
    assert!((p_gen - m.dot(&w)).abs() < 1e-13 * m.norm() * w.norm());
}
