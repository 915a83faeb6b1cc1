//! Unit tests of `src/frame.rs`.

use flexblade::frame::*;
use flexblade::substructure::skew;
use nalgebra::{Matrix3, Vector3};

/// `apply_nodes` (the AVX kernel where the CPU has it) against `apply` node by node.
#[test]
fn apply_nodes_equals_apply_at_every_node() {
    let old = Frame { xc: Vector3::new(0.1, -0.2, 0.3), vc: Vector3::new(1.0, 2.0, -0.5), ac: Vector3::new(-3.0, 0.4, 2.0), r: rodrigues(&Vector3::new(0.3, -0.2, 0.5)), omega: Vector3::new(1.6, 0.1, -0.2), alpha: Vector3::new(0.2, -0.3, 0.05) };
    let new = Frame { xc: Vector3::new(0.12, -0.19, 0.31), vc: Vector3::new(1.1, 1.9, -0.4), ac: Vector3::new(-2.9, 0.5, 2.1), r: rodrigues(&Vector3::new(0.31, -0.18, 0.52)), omega: Vector3::new(1.62, 0.12, -0.21), alpha: Vector3::new(0.21, -0.29, 0.06) };
    let map = old.rates_map(&new);
    let s3: Vec<f64> = (0..7).map(|j| 2.24 * j as f64).collect();
    let nf = 6 * s3.len();
    let col = |k: usize| -> Vec<f64> { (0..nf).map(|i| ((i * 7 + k * 3) % 11) as f64 * 0.01 - 0.05).collect() };
    let y = [col(0), col(1), col(2)];
    let (mut o1, mut o2) = (vec![f64::NAN; nf], vec![f64::NAN; nf]);
    map.apply_nodes(&s3, [&y[0], &y[1], &y[2]], [&mut o1, &mut o2]);
    let v3 = |c: &[f64], i: usize| Vector3::new(c[i], c[i + 1], c[i + 2]);
    for (j, s) in s3.iter().enumerate() {
        let i = 6 * j;
        let m = NodeMotion { x: v3(&y[0], i) + Vector3::new(0.0, 0.0, *s), xd: v3(&y[1], i), xdd: v3(&y[2], i), phi: Vector3::zeros(), phid: v3(&y[1], i + 3), phidd: v3(&y[2], i + 3) };
        let want = map.apply(&m);
        for (got, w) in [v3(&o1, i), v3(&o2, i), v3(&o1, i + 3), v3(&o2, i + 3)].iter().zip(want) {
            assert!((got - w).norm() <= 1e-13 * (1.0 + w.norm()), "node {j}: {got} against {w}");
        }
    }
}

#[test]
fn rates_map_equals_fixed_frame_kinematics_and_back() {
    // Independent route: fixed-frame kinematics of the point in the old frame, then its relative
    // motion in the new one (Eqs. 2, 5, 6 and their inverse).
    let old = Frame { xc: Vector3::new(0.3, -1.0, 2.0), vc: Vector3::new(0.5, 2.0, -1.0), ac: Vector3::new(-3.0, 0.4, 9.0), r: rodrigues(&Vector3::new(0.4, -0.2, 1.1)), omega: Vector3::new(1.6, 0.1, -0.05), alpha: Vector3::new(0.2, -0.3, 0.1) };
    let new = Frame { xc: Vector3::new(0.31, -0.98, 2.02), vc: Vector3::new(0.45, 2.1, -0.9), ac: Vector3::new(-2.5, 0.6, 8.0), r: rodrigues(&Vector3::new(0.42, -0.19, 1.13)), omega: Vector3::new(1.55, 0.12, -0.02), alpha: Vector3::new(0.25, -0.2, 0.05) };
    let m = NodeMotion { x: Vector3::new(0.02, -0.01, 11.2), xd: Vector3::new(0.3, -0.2, 0.01), xdd: Vector3::new(-1.0, 2.0, 0.1), phi: Vector3::new(0.01, -0.02, 0.005), phid: Vector3::new(0.1, 0.2, -0.3), phidd: Vector3::new(-0.5, 0.4, 0.7) };
    let (p, v, a) = old.point_kinematics(&m);
    let (q, wq, aq) = old.point_rotation(&m);
    let want = new.relative_motion(&p, &v, &a, &q, &wq, &aq);
    let got = old.rates_map(&new).apply(&m);
    for (g, w) in got.iter().zip([want.xd, want.xdd, want.phid, want.phidd]) {
        assert!((g - w).norm() <= 1e-12 * (1.0 + w.norm()), "{g} against {w}");
    }
}

/// Both branches (the small-angle series up to t = 0.1, sin and cos above) against the closed form
/// I cos t + n nᵀ (1 − cos t) + ñ sin t, from 1e-8 to the branch limit, just above it and up to
/// nearly π: within 2e-16 entry by entry (4e-16 above 1 rad), and orthogonal to round-off.
#[test]
fn rodrigues_series_equals_the_closed_form() {
    let closed = |th: &Vector3<f64>| {
        let t = th.norm();
        let n = th / t;
        let (s, c) = t.sin_cos();
        Matrix3::identity() * c + n * n.transpose() * (1.0 - c) + skew(&n) * s
    };
    let dir = Vector3::new(0.3, -0.5, 0.81).normalize();
    for t in [1e-8, 1e-5, 1e-3, 0.01, 0.05, 0.0999, 0.1, 0.1001, 0.5, 1.0, 2.0, 3.1] {
        let th = dir * t;
        let (r, want) = (rodrigues(&th), closed(&th));
        let tol = if t > 1.0 { 4e-16 } else { 2e-16 };
        assert!((r - want).abs().max() <= tol, "t = {t}: {}", (r - want).abs().max());
        assert!((r.transpose() * r - Matrix3::identity()).abs().max() <= 4e-16, "t = {t}: not orthogonal");
    }
}

#[test]
fn spurrier_inverts_rodrigues_up_to_pi() {
    for th in [
        Vector3::new(0.1, -0.2, 0.3),
        Vector3::new(3.0, 0.1, 0.0),
        Vector3::new(0.0, 0.0, -3.1),
        Vector3::new(1e-9, 0.0, 0.0),
        Vector3::new(-1.2, 2.2, 1.3).normalize() * 3.14159,
    ] {
        let back = spurrier(&rodrigues(&th));
        assert!((back - th).norm() < 1e-9 * (1.0 + th.norm()), "{th:?} -> {back:?}");
    }
    assert!(rodrigues(&Vector3::new(0.3, 0.2, 0.1)).determinant().sub(1.0).abs() < 1e-14);
}

trait Sub {
    fn sub(self, o: f64) -> f64;
}
impl Sub for f64 {
    fn sub(self, o: f64) -> f64 {
        self - o
    }
}

#[test]
fn update_of_a_rigidly_rotating_frame_recovers_its_motion() {
    // A frame at rest; the body rotates rigidly about x1 relative to it with small angle ψ,
    // rate ψ̇ and acceleration ψ̈. The update must align x3 with the chord and take over ω, α.
    let f = Frame::at_rest(Vector3::zeros(), Matrix3::identity());
    let (psi, psid, psidd) = (0.01f64, 0.3f64, -0.2f64);
    let len = 20.0;
    let e = Vector3::new(0.0, -psi.sin(), psi.cos()) * len;
    let ed = Vector3::new(0.0, -psi.cos(), -psi.sin()) * (len * psid);
    let edd = Vector3::new(0.0, psi.sin(), -psi.cos()) * (len * psid * psid) + Vector3::new(0.0, -psi.cos(), -psi.sin()) * (len * psidd);
    let zero = NodeMotion { x: Vector3::zeros(), xd: Vector3::zeros(), xdd: Vector3::zeros(), phi: Vector3::new(psi, 0.0, 0.0), phid: Vector3::new(psid, 0.0, 0.0), phidd: Vector3::new(psidd, 0.0, 0.0) };
    let b = NodeMotion { x: e, xd: ed, xdd: edd, ..zero };
    let g = f.updated(&zero, &b, FrameRates::NodeAccelerations, &Vector3::zeros());
    assert!((g.r - rodrigues(&Vector3::new(psi, 0.0, 0.0))).norm() < 1e-12);
    assert!((g.omega - Vector3::new(psid, 0.0, 0.0)).norm() < 1e-12);
    assert!((g.alpha - Vector3::new(psidd, 0.0, 0.0)).norm() < 1e-12);
}

#[test]
fn prediction_follows_an_origin_circling_with_the_frame() {
    // A frame turning at constant ω about the fixed x1 axis, its origin on a circle of radius r
    // about that axis (as substructure 2's frame in Section 5): the prediction must land on the
    // exact motion; Simpson's rule leaves O(Δt⁵) in x_c.
    let (w, r0, dt) = (1.6f64, 22.4f64, 0.02f64);
    let exact = |t: f64| {
        let rot = rodrigues(&Vector3::new(w * t, 0.0, 0.0));
        let p = rot * Vector3::new(0.0, 0.0, r0);
        let v = Vector3::new(w, 0.0, 0.0).cross(&p);
        let a = Vector3::new(w, 0.0, 0.0).cross(&v);
        Frame { xc: p, vc: v, ac: a, r: rot, omega: Vector3::new(w, 0.0, 0.0), alpha: Vector3::zeros() }
    };
    let mut f = exact(0.3);
    f.predict(dt);
    let g = exact(0.3 + dt);
    assert!((f.r - g.r).norm() < 1e-14, "R");
    assert!((f.vc - g.vc).norm() < 1e-12 * g.vc.norm(), "v_c {:?} against {:?}", f.vc, g.vc);
    assert!((f.ac - g.ac).norm() < 1e-12 * g.ac.norm(), "a_c {:?} against {:?}", f.ac, g.ac);
    assert!((f.xc - g.xc).norm() < 1e-9 * r0, "x_c off by {:e}", (f.xc - g.xc).norm());
    // Without rotation it is the parabola of Eq. 34.
    let mut h = Frame { xc: Vector3::new(1.0, 2.0, 3.0), vc: Vector3::new(0.5, -0.2, 0.1), ac: Vector3::new(0.3, 0.1, -0.4), r: Matrix3::identity(), omega: Vector3::zeros(), alpha: Vector3::zeros() };
    let h0 = h;
    h.predict(dt);
    assert!((h.xc - (h0.xc + h0.vc * dt + h0.ac * (0.5 * dt * dt))).norm() < 1e-15);
    assert!((h.vc - (h0.vc + h0.ac * dt)).norm() < 1e-15 && (h.ac - h0.ac).norm() < 1e-15);
}

#[test]
fn step_difference_rates_take_the_change_of_the_updated_velocities() {
    // A frame predicted over Δt; the body's chord turns a little faster than predicted and node A
    // moves a little faster: α and a_c grow by those velocity changes over Δt.
    let dt = 0.02;
    let f = Frame { xc: Vector3::zeros(), vc: Vector3::new(0.0, 1.0, 0.0), ac: Vector3::new(0.0, 0.0, -2.0), r: Matrix3::identity(), omega: Vector3::new(1.6, 0.0, 0.0), alpha: Vector3::new(0.2, 0.0, 0.0) };
    let (len, dw, dv) = (20.0, 1e-3, Vector3::new(0.0, 2e-3, 0.0));
    let zero = NodeMotion { x: Vector3::zeros(), xd: dv, xdd: Vector3::zeros(), phi: Vector3::zeros(), phid: Vector3::zeros(), phidd: Vector3::zeros() };
    // Node B on the x3 axis with the extra chord rate dw about x1: relative velocity dv − dw ℓ e2.
    let b = NodeMotion { x: Vector3::new(0.0, 0.0, len), xd: dv + Vector3::new(0.0, -dw * len, 0.0), ..zero };
    let g = f.updated(&zero, &b, FrameRates::StepDifferences { dt }, &Vector3::zeros());
    assert!((g.omega - (f.omega + Vector3::new(dw, 0.0, 0.0))).norm() < 1e-12, "ω {:?}", g.omega);
    assert!((g.alpha - (f.alpha + Vector3::new(dw / dt, 0.0, 0.0))).norm() < 1e-9, "α {:?}", g.alpha);
    assert!((g.ac - (f.ac + dv / dt)).norm() < 1e-9, "a_c {:?}", g.ac);
    // The twist rate is the root's spin about the new x3 (here the fixed x̄3), whatever the nodes'
    // twist rates; α3 its change over the step.
    let twisting = NodeMotion { phid: Vector3::new(0.0, 0.0, 5.0), ..b };
    let g = f.updated(&zero, &twisting, FrameRates::StepDifferences { dt }, &Vector3::new(1.6, 0.0, 0.7));
    assert!((g.omega[2] - 0.7).abs() < 1e-12 && (g.alpha[2] - 0.7 / dt).abs() < 1e-9, "ω {:?}, α {:?}", g.omega, g.alpha);
}

#[test]
fn re_expression_preserves_fixed_frame_motion() {
    let f = Frame { xc: Vector3::new(0.1, 0.2, 0.3), vc: Vector3::new(1.0, -1.0, 0.5), ac: Vector3::new(0.1, 0.0, -0.3), r: rodrigues(&Vector3::new(0.2, -0.1, 0.4)), omega: Vector3::new(1.5, 0.1, -0.2), alpha: Vector3::new(0.1, 0.2, 0.3) };
    let g = Frame { xc: Vector3::new(0.0, 0.3, 0.2), r: rodrigues(&Vector3::new(0.25, -0.12, 0.38)), omega: Vector3::new(1.4, 0.0, -0.1), ..f };
    let m = NodeMotion { x: Vector3::new(0.01, 0.02, 5.0), xd: Vector3::new(0.1, 0.0, 0.0), xdd: Vector3::new(0.0, 0.3, 0.0), phi: Vector3::new(0.01, -0.02, 0.03), phid: Vector3::new(0.1, 0.2, 0.0), phidd: Vector3::new(0.0, 0.0, 1.0) };
    let (p, v, a) = f.point_kinematics(&m);
    let (q, wq, aq) = f.point_rotation(&m);
    let m2 = g.relative_motion(&p, &v, &a, &q, &wq, &aq);
    let (p2, v2, a2) = g.point_kinematics(&m2);
    let (q2, wq2, aq2) = g.point_rotation(&m2);
    for (x, y) in [(p, p2), (v, v2), (a, a2), (wq, wq2), (aq, aq2)] {
        assert!((x - y).norm() < 1e-12);
    }
    assert!((q - q2).norm() < 1e-12);
}
