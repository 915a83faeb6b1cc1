//! Rates of rotation vectors and the angular rates they stand for.
//!
//! A node's rotation relative to its body's frame is the rotation vector φ, R* = R exp(φ̃): the
//! joints and the clamp hold exp(φ̃) exactly (`assembly`), and Newmark integrates φ additively, so φ̇
//! and φ̈ are the rates of the vector φ. The node's angular velocity relative to the frame is not φ̇
//! but Ω = J(φ) φ̇, and its angular acceleration Ω̇ = J(φ) φ̈ + J̇ φ̇, with J the left Jacobian of
//! SO(3), d/dt exp(φ̃) = (J(φ) φ̇)~ exp(φ̃) (Bullo & Murray 1995; Iserles et al., "Lie-group methods",
//! Acta Numerica 2000, Sec. 2.3):
//!   J(φ) v = v + a φ × v + b φ × (φ × v),  a = (1 − cos t) / t²,  b = (t − sin t) / t³,  t = |φ|.
//! The two differ by ½ φ × φ̇ to first order. Wherever rates are turned into angular velocities
//! (a frame update's re-expression of the state in the new frame, the frame's own twist rate from
//! its nodes, Eq. 51, and the outputs), using φ̇ itself made the re-expression change the body's
//! absolute angular velocity by about ½ |φ| times the change of the frame's angular velocity: nothing
//! for the small rotations of the paper's scene, but a feedback that grew without bound once the
//! nodes' rotations relative to their frame's chord reached 0.1 rad (issue 18: a clamped beam
//! under a large tip load, reduced and full models alike).

use nalgebra::{Matrix3, Vector3};

/// a(t) = (1 − cos t)/t², b(t) = (t − sin t)/t³, a'(t)/t and b'(t)/t, and c(t) of J⁻¹ (below), by
/// their series for t < 0.1 (first terms left out below 1e-16 there) and in closed form above.
fn coefficients(t2: f64) -> [f64; 5] {
    if t2 < 0.01 {
        [
            0.5 - t2 / 24.0 + t2 * t2 / 720.0 - t2 * t2 * t2 / 40320.0,
            1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0 - t2 * t2 * t2 / 362880.0,
            -1.0 / 12.0 + t2 / 180.0 - t2 * t2 / 6720.0 + t2 * t2 * t2 / 453600.0,
            -1.0 / 60.0 + t2 / 1260.0 - t2 * t2 / 60480.0 + t2 * t2 * t2 / 4989600.0,
            1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0 + t2 * t2 * t2 / 1209600.0,
        ]
    } else {
        let t = t2.sqrt();
        let (s, c) = t.sin_cos();
        let a = (1.0 - c) / t2;
        let b = (t - s) / (t2 * t);
        let da = (t * s - 2.0 * (1.0 - c)) / (t2 * t2);
        let db = ((1.0 - c) * t - 3.0 * (t - s)) / (t2 * t2 * t);
        let cc = (1.0 - t * s / (2.0 * (1.0 - c))) / t2;
        [a, b, da, db, cc]
    }
}

/// J(φ) v, the left Jacobian of SO(3) applied to v.
pub fn left_jacobian_mul(phi: &Vector3<f64>, v: &Vector3<f64>) -> Vector3<f64> {
    let [a, b, ..] = coefficients(phi.norm_squared());
    let pv = phi.cross(v);
    v + pv * a + phi.cross(&pv) * b
}

/// J(φ)⁻¹ v = v − ½ φ × v + c φ × (φ × v), c = (1 − (t/2) cot(t/2)) / t².
pub fn left_jacobian_solve(phi: &Vector3<f64>, v: &Vector3<f64>) -> Vector3<f64> {
    let [.., c] = coefficients(phi.norm_squared());
    let pv = phi.cross(v);
    v - pv * 0.5 + phi.cross(&pv) * c
}

/// J(φ) as a matrix, I + a φ̃ + b φ̃².
pub fn left_jacobian(phi: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::from_columns(&[left_jacobian_mul(phi, &Vector3::x()), left_jacobian_mul(phi, &Vector3::y()), left_jacobian_mul(phi, &Vector3::z())])
}

/// ∂/∂φ (J(φ)ᵀ v) for a constant v: with Jᵀ v = v − a φ × v + b φ × (φ × v),
///   a ṽ + (v × φ)(a'/t) φᵀ + b [(φ·v) I + φ vᵀ − 2 v φᵀ] + (φ (φ·v) − v t²)(b'/t) φᵀ.
/// The generalized force of a moment m (frame components) on a rotation vector is Jᵀ m, since the
/// node turns at J φ̇; this is its load stiffness (`station`).
pub fn left_jacobian_transpose_derivative(phi: &Vector3<f64>, v: &Vector3<f64>) -> Matrix3<f64> {
    let t2 = phi.norm_squared();
    let [a, b, da, db, _] = coefficients(t2);
    let pv = phi.dot(v);
    let vt = Matrix3::new(0.0, -v[2], v[1], v[2], 0.0, -v[0], -v[1], v[0], 0.0);
    vt * a + v.cross(phi) * (phi.transpose() * da) + (Matrix3::identity() * pv + phi * v.transpose() - v * phi.transpose() * 2.0) * b + (phi * pv - v * t2) * (phi.transpose() * db)
}

/// J̇ φ̇ = (a'/t)(φ·φ̇) φ × φ̇ + (b'/t)(φ·φ̇) φ × (φ × φ̇) + b φ̇ × (φ × φ̇), the derivative of J along
/// φ̇ applied to φ̇ (the term φ × (φ̇ × φ̇) of b's part vanishes).
fn jacobian_rate_mul(phi: &Vector3<f64>, phid: &Vector3<f64>, k: &[f64; 5]) -> Vector3<f64> {
    let [_, b, da, db, _] = *k;
    let d = phi.dot(phid);
    let pv = phi.cross(phid);
    pv * (da * d) + phi.cross(&pv) * (db * d) + phid.cross(&pv) * b
}

/// The angular velocity and acceleration relative to the frame, (Ω, Ω̇) = (J φ̇, J φ̈ + J̇ φ̇), of a
/// node at rotation vector φ with rates φ̇, φ̈.
pub fn angular_rates(phi: &Vector3<f64>, phid: &Vector3<f64>, phidd: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let k = coefficients(phi.norm_squared());
    let j = |v: &Vector3<f64>| {
        let pv = phi.cross(v);
        v + pv * k[0] + phi.cross(&pv) * k[1]
    };
    (j(phid), j(phidd) + jacobian_rate_mul(phi, phid, &k))
}

/// The inverse of `angular_rates`: the rates (φ̇, φ̈) of the rotation vector φ of a node turning at
/// (Ω, Ω̇) relative to the frame.
pub fn rotation_vector_rates(phi: &Vector3<f64>, om: &Vector3<f64>, omd: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let k = coefficients(phi.norm_squared());
    let jinv = |v: &Vector3<f64>| {
        let pv = phi.cross(v);
        v - pv * 0.5 + phi.cross(&pv) * k[4]
    };
    let phid = jinv(om);
    let phidd = jinv(&(omd - jacobian_rate_mul(phi, &phid, &k)));
    (phid, phidd)
}
