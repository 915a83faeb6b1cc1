//! Point loads at the load stations (`load_stations`): a force and a moment per station, in fixed
//! components or along the station's deformed blade frame (follower loads), their generalized
//! forces on a body's coordinates and their load stiffness.
//!
//! A station reads its body through a point observer O (6 rows: displacement u and rotation vector φ
//! at the station's reference position, the shape functions at that point). Its blade frame is
//! R exp(φ̃) (R the body's moving frame), the same as the outputs `station[i].dcm` report, and it
//! turns at R (ω + J(φ) φ̇) (`rotvec`). The generalized force is Oᵀ [f; J(φ)ᵀ m] with f, m the loads
//! in frame components: the power of the loads, F·v + M·ω, is then exactly that force times ż, so
//! the loads do work on the station's motion as the outputs report it.

use crate::frame::rodrigues;
use crate::rotvec::{left_jacobian, left_jacobian_transpose_derivative};
use nalgebra::{Matrix3, Vector3};

/// The loads of one station in frame components (f, m), from the given components: fixed-frame
/// ones turned by Rᵀ, blade-frame ones by exp(φ̃).
#[inline]
pub fn frame_loads(r: &Matrix3<f64>, phi: &Vector3<f64>, f: &Vector3<f64>, m: &Vector3<f64>, follower: bool) -> (Vector3<f64>, Vector3<f64>) {
    if follower {
        let e = rodrigues(phi);
        (e * f, e * m)
    } else {
        (r.transpose() * f, r.transpose() * m)
    }
}

/// The six rows [f; J(φ)ᵀ m] that Oᵀ maps onto the body's coordinates.
#[inline]
pub fn point_force(phi: &Vector3<f64>, f: &Vector3<f64>, m: &Vector3<f64>) -> [f64; 6] {
    // J(φ)ᵀ = I − a φ̃ + b φ̃² = J(−φ).
    let jm = if m.iter().all(|v| *v == 0.0) { Vector3::zeros() } else { crate::rotvec::left_jacobian_mul(&-phi, m) };
    [f[0], f[1], f[2], jm[0], jm[1], jm[2]]
}

/// ∂[f; Jᵀ m]/∂φ (6 × 3, as three columns of six) with the frame held (a Newton iteration's):
/// fixed-frame loads only through Jᵀ (∂(Jᵀ m)/∂φ); follower loads f = exp(φ̃) f_b, m = exp(φ̃) m_b
/// also turn, ∂f/∂φ = −f̃ J, ∂(Jᵀ m)/∂φ = ∂(Jᵀ m)/∂φ|_m − Jᵀ m̃ J.
pub fn load_stiffness(phi: &Vector3<f64>, f: &Vector3<f64>, m: &Vector3<f64>, follower: bool) -> [[f64; 6]; 3] {
    let mut top = Matrix3::zeros();
    let mut bottom = left_jacobian_transpose_derivative(phi, m);
    if follower {
        let j = left_jacobian(phi);
        top = -f.cross_matrix() * j;
        bottom -= j.transpose() * m.cross_matrix() * j;
    }
    std::array::from_fn(|c| [top[(0, c)], top[(1, c)], top[(2, c)], bottom[(0, c)], bottom[(1, c)], bottom[(2, c)]])
}
