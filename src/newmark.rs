//! Time integration: the paper's nonlinear Newmark with numerical damping (Eqs. 38-40, Géradin &
//! Rixen) and generalized-α (Chung & Hulbert 1993) in the form Arnold & Brüls (2007) give for
//! constrained mechanical systems.
//!
//! Generalized-α keeps the equations of motion and the constraints at t_{n+1} and advances positions
//! and velocities with a pseudo-acceleration a (Arnold & Brüls, Eqs. 5-7):
//!   q_{n+1} = q_n + h q̇_n + h² (½ − β) a_n + h² β a_{n+1},
//!   q̇_{n+1} = q̇_n + h (1 − γ) a_n + h γ a_{n+1},
//!   (1 − α_m) a_{n+1} + α_m a_n = (1 − α_f) q̈_{n+1} + α_f q̈_n,
//! with α_m = (2ρ∞ − 1)/(ρ∞ + 1), α_f = ρ∞/(ρ∞ + 1), γ = ½ + α_f − α_m, β = ¼ (γ + ½)²: second
//! order, unconditionally stable, spectral radius ρ∞ at infinite frequency. For the Newton iteration
//! on q̈_{n+1} the relations are Newmark's with β' = β (1 − α_f)/(1 − α_m) for q̈ and the same γ/β
//! for q̇; the paper's Newmark is α_m = α_f = 0, for which a = q̈. ρ∞ = 1 (α_m = α_f = ½) with
//! a_0 = q̈_0 is the trapezoidal rule, the paper's Newmark at α = 0.

/// Integration parameters: γ, β and the generalized-α weights α_m, α_f (zero for Newmark).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Newmark {
    pub gamma: f64,
    pub beta: f64,
    pub alpha_m: f64,
    pub alpha_f: f64,
}

impl Newmark {
    /// The paper's Newmark: γ = ½ + α, β = ¼ (1 + α)² (Eq. 39).
    pub fn new(alpha: f64) -> Self {
        Newmark { gamma: 0.5 + alpha, beta: 0.25 * (1.0 + alpha).powi(2), alpha_m: 0.0, alpha_f: 0.0 }
    }

    /// Generalized-α with spectral radius ρ∞ ∈ [0, 1] at infinite frequency (Chung & Hulbert 1993).
    pub fn generalized_alpha(rho_inf: f64) -> Self {
        let alpha_m = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0);
        let alpha_f = rho_inf / (rho_inf + 1.0);
        let gamma = 0.5 + alpha_f - alpha_m;
        Newmark { gamma, beta: 0.25 * (gamma + 0.5).powi(2), alpha_m, alpha_f }
    }

    /// Whether this is the trapezoidal rule (γ = ½: Newmark at α = 0, generalized-α at ρ∞ = 1), whose
    /// raw multipliers on the index-3 equations do not converge (`System::consistent_multipliers`).
    pub fn is_trapezoidal(&self) -> bool {
        (self.gamma - 0.5).abs() <= 1e-12
    }

    /// Whether the pseudo-acceleration differs from the acceleration (generalized-α), so that it is
    /// state of its own (`State::acc`).
    pub fn has_pseudo_acceleration(&self) -> bool {
        self.alpha_m != 0.0 || self.alpha_f != 0.0
    }

    /// β' = β (1 − α_f)/(1 − α_m): q_{n+1} moves by β' h² times a change of q̈_{n+1}.
    fn beta_acc(&self) -> f64 {
        self.beta * (1.0 - self.alpha_f) / (1.0 - self.alpha_m)
    }

    /// Coefficients of M and C in the effective stiffness K̂ = M/(β'Δt²) + γ/(βΔt) C + K (Eq. 39).
    pub fn coefficients(&self, dt: f64) -> (f64, f64) {
        (1.0 / (self.beta_acc() * dt * dt), self.gamma / (self.beta * dt))
    }

    /// Prediction with q̈_{n+1} = q̈_n. Newmark (`acc` empty): the Taylor expansion of Eq. 38, z +=
    /// Δt ż + ½Δt² z̈, ż += Δt z̈. Generalized-α: a_{n+1} = (q̈_n − α_m a_n)/(1 − α_m), and z, ż by
    /// the relations above; `acc` holds a_n and comes back as a_{n+1}.
    pub fn predict(&self, dt: f64, z: &mut [f64], zd: &mut [f64], zdd: &[f64], acc: &mut [f64]) {
        if acc.is_empty() {
            for i in 0..z.len() {
                z[i] += dt * zd[i] + 0.5 * dt * dt * zdd[i];
                zd[i] += dt * zdd[i];
            }
            return;
        }
        let (g, b, am) = (self.gamma, self.beta, self.alpha_m);
        for i in 0..z.len() {
            let a0 = acc[i];
            let a1 = (zdd[i] - am * a0) / (1.0 - am);
            z[i] += dt * zd[i] + dt * dt * ((0.5 - b) * a0 + b * a1);
            zd[i] += dt * ((1.0 - g) * a0 + g * a1);
            acc[i] = a1;
        }
    }

    /// Correction by Δz (Eq. 40): z += Δz, ż += γ/(βΔt) Δz, z̈ += Δz/(β'Δt²), a += Δz/(βΔt²).
    pub fn correct(&self, dt: f64, dz: &[f64], z: &mut [f64], zd: &mut [f64], zdd: &mut [f64], acc: &mut [f64]) {
        let (a0, a1) = self.coefficients(dt);
        for i in 0..z.len() {
            z[i] += dz[i];
            zd[i] += a1 * dz[i];
            zdd[i] += a0 * dz[i];
        }
        let aa = 1.0 / (self.beta * dt * dt);
        for (a, d) in acc.iter_mut().zip(dz) {
            *a += aa * d;
        }
    }

    /// The amplification matrix of (x, v, a, q̈) over one step for an undamped oscillator of circular
    /// frequency ω and step Δt (for checks of the numerical damping). For Newmark a = q̈.
    fn amplification(&self, omega: f64, dt: f64) -> nalgebra::Matrix4<f64> {
        let (g, b, am, af) = (self.gamma, self.beta, self.alpha_m, self.alpha_f);
        let (h, w2) = (dt, omega * omega);
        // Unknown x1 from q̈1 = −ω² x1, a1 = ((1 − α_f) q̈1 + α_f q̈0 − α_m a0)/(1 − α_m),
        // x1 = x0 + h v0 + h²((½ − β) a0 + β a1): x1 (1 + c ω²) = x0 + h v0 + h² (½ − β) a0 + h² β (α_f q̈0 − α_m a0)/(1 − α_m).
        let c = h * h * b * (1.0 - af) / (1.0 - am);
        let d = 1.0 + c * w2;
        // Rows as functions of (x0, v0, a0, q̈0).
        let x = [1.0 / d, h / d, h * h * ((0.5 - b) - b * am / (1.0 - am)) / d, h * h * b * af / (1.0 - am) / d];
        let qdd = x.map(|e| -w2 * e);
        let a: [f64; 4] = std::array::from_fn(|j| ((1.0 - af) * qdd[j] + af * [0.0, 0.0, 0.0, 1.0][j] - am * [0.0, 0.0, 1.0, 0.0][j]) / (1.0 - am));
        let v: [f64; 4] = std::array::from_fn(|j| [0.0, 1.0, 0.0, 0.0][j] + h * ((1.0 - g) * [0.0, 0.0, 1.0, 0.0][j] + g * a[j]));
        nalgebra::Matrix4::from_row_slice(&[x[0], x[1], x[2], x[3], v[0], v[1], v[2], v[3], a[0], a[1], a[2], a[3], qdd[0], qdd[1], qdd[2], qdd[3]])
    }

    /// The numerical damping ratio ξ and the relative period error T̄/T − 1 of an undamped oscillator
    /// of circular frequency ω integrated with step Δt: from the principal eigenvalue pair
    /// λ = exp((−ξ ± i √(1 − ξ²)) ω̄ Δt) of the amplification matrix (Hilber, Hughes & Taylor 1977).
    pub fn numerical_damping(&self, omega: f64, dt: f64) -> (f64, f64) {
        let m = self.amplification(omega, dt);
        // The principal pair: the eigenvalue with the largest imaginary part.
        let l = m.complex_eigenvalues().iter().copied().fold(nalgebra::Complex::new(0.0, 0.0), |b, e| if e.im > b.im { e } else { b });
        let (ln_r, arg) = (l.norm().ln(), l.arg());
        let xi = -ln_r / (ln_r * ln_r + arg * arg).sqrt();
        let omega_bar = (ln_r * ln_r + arg * arg).sqrt() / dt;
        (xi, omega / omega_bar * (1.0 - xi * xi).sqrt().recip() - 1.0)
    }

    /// Spectral radius of the amplification matrix for an undamped oscillator of circular frequency
    /// ω and step Δt.
    pub fn spectral_radius(&self, omega: f64, dt: f64) -> f64 {
        let m = self.amplification(omega, dt);
        // For Newmark a and q̈ are one variable: drop the duplicate (its eigenvalue is 0).
        m.complex_eigenvalues().iter().map(|e| e.norm()).fold(0.0, f64::max)
    }
}
