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


#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eq55_values_as_restated() {
        let l = SceneLoad::default();
        // Peak of the speed-up at t1/2: ½ P0 (1 − cos π) = P0, edgewise in the moving frame.
        assert!((l.at(5.0).0[1] - l.p0).abs() < 1e-9);
        assert_eq!(l.at(5.0).1, Vector3::zeros());
        // Ramp: P1 (2τ − τ²) at τ = ½ is ¾ P1, and P1 at t2, along the fixed x̄1.
        assert!((l.at(15.0).1[0] - 0.75 * l.p1).abs() < 1e-9);
        assert!((l.at(20.0).1[0] - l.p1).abs() < 1e-9);
        // Operating load: its mean over a period of Ωn is P1 (1 − p).
        let period = 2.0 * std::f64::consts::PI / l.omega_n;
        let n = 1000;
        let mean: f64 = (0..n).map(|k| l.at(20.0 + (k as f64 + 0.5) * period / n as f64).1[0]).sum::<f64>() / n as f64;
        assert!((mean - l.p1 * (1.0 - l.p)).abs() < 1e-6 * l.p1);
    }
}
