//! Nonlinear Newmark integration with numerical damping (Eqs. 38-40, Géradin & Rixen).

/// Newmark parameters γ = ½ + α, β = ¼ (1 + α)² (Eq. 39).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Newmark {
    pub gamma: f64,
    pub beta: f64,
}

impl Newmark {
    pub fn new(alpha: f64) -> Self {
        Newmark { gamma: 0.5 + alpha, beta: 0.25 * (1.0 + alpha).powi(2) }
    }

    /// Coefficients of M and C in the effective stiffness K̂ = M/(βΔt²) + γ/(βΔt) C + K (Eq. 39).
    pub fn coefficients(&self, dt: f64) -> (f64, f64) {
        (1.0 / (self.beta * dt * dt), self.gamma / (self.beta * dt))
    }

    /// Taylor prediction (Eq. 38): z += Δt ż + ½Δt² z̈, ż += Δt z̈, z̈ unchanged.
    pub fn predict(dt: f64, z: &mut [f64], zd: &mut [f64], zdd: &[f64]) {
        for i in 0..z.len() {
            z[i] += dt * zd[i] + 0.5 * dt * dt * zdd[i];
            zd[i] += dt * zdd[i];
        }
    }

    /// Correction (Eq. 40): z += Δz, ż += γ/(βΔt) Δz, z̈ += Δz/(βΔt²).
    pub fn correct(&self, dt: f64, dz: &[f64], z: &mut [f64], zd: &mut [f64], zdd: &mut [f64]) {
        let (a0, a1) = self.coefficients(dt);
        for i in 0..z.len() {
            z[i] += dz[i];
            zd[i] += a1 * dz[i];
            zdd[i] += a0 * dz[i];
        }
    }

    /// Spectral radius of the amplification matrix for an undamped oscillator of circular frequency ω
    /// and step Δt (for checks of the numerical damping).
    pub fn spectral_radius(&self, omega: f64, dt: f64) -> f64 {
        // Recurrence of (x, v, a) for ẍ + ω² x = 0 written as a 3 × 3 linear map.
        let (g, b) = (self.gamma, self.beta);
        let h = dt;
        let w2 = omega * omega;
        // a_{n+1} = −ω² x_{n+1}; x_{n+1} = x + h v + h²((½−β) a + β a_{n+1}).
        let d = 1.0 + b * h * h * w2;
        // x_{n+1} as a function of (x, v, a)
        let x = [1.0 / d, h / d, h * h * (0.5 - b) / d];
        let a = [-w2 * x[0], -w2 * x[1], -w2 * x[2]];
        let v = [h * g * a[0], 1.0 + h * g * a[1], h * (1.0 - g) + h * g * a[2]];
        let m = nalgebra::Matrix3::new(x[0], x[1], x[2], v[0], v[1], v[2], a[0], a[1], a[2]);
        m.complex_eigenvalues().iter().map(|e| e.norm()).fold(0.0, f64::max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trapezoidal_rule_is_undamped_and_alpha_damps() {
        let n0 = Newmark::new(0.0);
        assert!((n0.spectral_radius(5.0, 0.02) - 1.0).abs() < 1e-12);
        let n = Newmark::new(0.08);
        let r = n.spectral_radius(5.0, 0.02);
        assert!(r < 1.0 && r > 0.99, "{r}");
    }

    #[test]
    fn one_dof_oscillator_follows_the_exact_solution_at_second_order() {
        // ẍ + ω² x = 0 with x(0) = 1: error at t = 1 s for two steps, ratio ≈ 4 for α = 0.
        let w = 3.0;
        let err = |dt: f64| {
            let nm = Newmark::new(0.0);
            let (mut x, mut v, mut a) = ([1.0], [0.0], [-w * w]);
            let (a0, _) = nm.coefficients(dt);
            for _ in 0..(1.0 / dt).round() as usize {
                Newmark::predict(dt, &mut x, &mut v, &a);
                let r = -a[0] - w * w * x[0];
                let dz = [r / (a0 + w * w)];
                nm.correct(dt, &dz, &mut x, &mut v, &mut a);
            }
            (x[0] - (w * 1.0f64).cos()).abs()
        };
        let ratio = err(0.01) / err(0.005);
        assert!((ratio - 4.0).abs() < 0.1, "{ratio}");
    }
}
