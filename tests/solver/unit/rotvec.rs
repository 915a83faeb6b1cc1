//! Unit tests of `src/rotvec.rs`.

use flexblade::rotvec::*;
use nalgebra::Vector3;
use flexblade::frame::{rodrigues, spurrier};

/// Angular velocity of exp(φ(t)~) by central differences: vee(Ṙ Rᵀ).
fn numeric_omega(phi: &Vector3<f64>, phid: &Vector3<f64>, h: f64) -> Vector3<f64> {
    let r = |t: f64| rodrigues(&(phi + phid * t));
    spurrier(&(r(h) * r(-h).transpose())) / (2.0 * h)
}

/// J against the angular velocity of exp(φ(t)~) (central differences, 1e-9), J⁻¹ J = I (1e-14),
/// and J̇ φ̇ against differences of J(φ + t φ̇) φ̇ (1e-8), on both sides of the series' switch.
#[test]
fn jacobian_is_the_angular_velocity_of_the_exponential() {
    for scale in [1e-4, 0.05, 0.099, 0.101, 0.3, 1.2, 2.5] {
        let phi = Vector3::new(0.3, -0.8, 0.52).normalize() * scale;
        let phid = Vector3::new(-0.7, 0.2, 1.1);
        let phidd = Vector3::new(0.4, -1.3, 0.25);
        let (om, omd) = angular_rates(&phi, &phid, &phidd);
        let num = numeric_omega(&phi, &phid, 1e-5);
        assert!((om - num).norm() < 1e-9, "|φ| = {scale}: J φ̇ = {om} against {num}");
        assert!((left_jacobian_mul(&phi, &phid) - om).norm() < 1e-15);
        let back = left_jacobian_solve(&phi, &om);
        assert!((back - phid).norm() < 1e-14, "|φ| = {scale}: J⁻¹ J φ̇ = {back}");
        // Ω̇ = d/dt J(φ(t)) φ̇(t) along φ(t) = φ + t φ̇ + ½ t² φ̈, φ̇(t) = φ̇ + t φ̈.
        let h = 1e-5;
        let at = |t: f64| left_jacobian_mul(&(phi + phid * t + phidd * (0.5 * t * t)), &(phid + phidd * t));
        let num_d = (at(h) - at(-h)) / (2.0 * h);
        assert!((omd - num_d).norm() < 1e-8, "|φ| = {scale}: Ω̇ = {omd} against {num_d}");
        let (pd, pdd) = rotation_vector_rates(&phi, &om, &omd);
        assert!((pd - phid).norm() < 1e-14 && (pdd - phidd).norm() < 1e-13, "|φ| = {scale}: round trip {pd} {pdd}");
    }
}

/// ∂(Jᵀ v)/∂φ against central differences (1e-8), on both sides of the series' switch.
#[test]
fn jacobian_transpose_derivative_against_differences() {
    let v = Vector3::new(0.7, -1.2, 0.4);
    for scale in [0.0, 1e-3, 0.05, 0.099, 0.101, 0.4, 1.5] {
        let phi = Vector3::new(0.3, -0.8, 0.52).normalize() * scale;
        let d = left_jacobian_transpose_derivative(&phi, &v);
        let h = 1e-6;
        for c in 0..3 {
            let e = Vector3::ith(c, h);
            let num = (left_jacobian(&(phi + e)).transpose() * v - left_jacobian(&(phi - e)).transpose() * v) / (2.0 * h);
            assert!((d.column(c) - num).norm() < 1e-8, "|φ| = {scale}, column {c}: {} against {num}", d.column(c));
        }
    }
}

/// At φ = 0 the rates are the angular rates.
#[test]
fn rates_at_zero_rotation_are_angular_rates() {
    let (v, a) = (Vector3::new(1.0, 2.0, 3.0), Vector3::new(-0.5, 0.1, 0.7));
    assert_eq!(angular_rates(&Vector3::zeros(), &v, &a), (v, a));
    assert_eq!(rotation_vector_rates(&Vector3::zeros(), &v, &a), (v, a));
}
