//! The 12-DOF 3D Bernoulli-Euler beam element (Eq. 7), placeholder.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section { pub mu: f64, pub ea: f64, pub ei1: f64, pub ei2: f64, pub gk: f64, pub twist: f64, pub rho_ip: f64 }
