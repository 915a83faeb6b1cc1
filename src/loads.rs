//! The Section 5 load of Eq. 55 (restated in the issues, since the paper's text garbles it).

use nalgebra::Vector3;

/// The load of Eq. 55, with every constant a parameter (defaults as in Section 5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SceneLoad {
    /// Edgewise speed-up amplitude, N (negative, so that ω1 > 0). (default: -3.5e4)
    pub p0: f64,
    /// Flapwise load along x̄1, N. (default: 1.5e5)
    pub p1: f64,
    /// Relative harmonic amplitude, in [0, 1]. (default: 0.1)
    pub p: f64,
    /// End of the speed-up, s. (default: 10)
    pub t1: f64,
    /// End of the flap-load ramp, s. (default: 20)
    pub t2: f64,
    /// Nominal rotor speed and harmonic frequency, rad/s. (default: 1.6)
    pub omega_n: f64,
}

impl Default for SceneLoad {
    fn default() -> Self {
        SceneLoad { p0: -3.5e4, p1: 1.5e5, p: 0.1, t1: 10.0, t2: 20.0, omega_n: 1.6 }
    }
}

impl SceneLoad {
    /// The load at time t: (moving-frame force, fixed-frame force); one of the two is zero.
    pub fn at(&self, t: f64) -> (Vector3<f64>, Vector3<f64>) {
        if t <= self.t1 {
            let v = 0.5 * self.p0 * (1.0 - (2.0 * std::f64::consts::PI * t / self.t1).cos());
            (Vector3::new(0.0, v, 0.0), Vector3::zeros())
        } else if t <= self.t2 {
            let tau = (t - self.t1) / (self.t2 - self.t1);
            (Vector3::zeros(), Vector3::new(self.p1 * (2.0 * tau - tau * tau), 0.0, 0.0))
        } else {
            (Vector3::zeros(), Vector3::new(self.p1 * (1.0 + self.p * (self.omega_n * (t - self.t2)).cos() - self.p), 0.0, 0.0))
        }
    }
}
