//! Consistent multipliers: λ from the index-1 equations at a step's converged position and velocity.
//!
//! The trapezoidal rule (Newmark at α = 0, generalized-α at ρ∞ = 1) applied to the index-3 equations
//! keeps positions and velocities second order, but its accelerations and multipliers carry an error
//! that alternates in sign from step to step, undamped, and that does not shrink with Δt (Cardona &
//! Géradin 1989): the raw root loads do not converge. The multipliers of the index-1 system at the
//! step's (q, q̇),
//!
//!   [M Bᵀ; B 0] [q̈; λ] = [f − g(q, q̇); −γ(q, q̇)],   B q̈ + γ = Φ̈,
//!
//! depend on (q, q̇) alone and converge with them. They are found as a correction of the step's
//! (q̈, λ), whose residual of the equations of motion is zero already: [M Bᵀ; B 0] [Δq̈; Δλ] =
//! [r; −Φ̈(q, q̇, q̈)], with Φ̈ the constraints' second time derivative along the step's motion (the
//! relative coordinates' quadratic path and the frames' own kinematics), taken by a central second
//! difference.

use super::{HubRates, State, StepInputs, System};
use crate::assembly::HubPose;
use crate::error::SolverError;
use crate::linsolve::SparseKkt;

/// Half-width of the central difference that gives Φ̈, s. The path is quadratic in the relative
/// coordinates and smooth in the frames' rotation, so the truncation error is O(τ² ω⁴ L) (1e-6 of
/// the centripetal acceleration at 1 rad/s); the round-off, ε L / τ², is 5e-9 m/s² for L = 45 m.
const TAU: f64 = 1e-3;

impl System {
    /// The multipliers of the index-1 equations at the state's position and velocity (module doc),
    /// `rates` the hub's motion over the step that ended at `s`. Leaves K̂'s factorization for the
    /// next step untouched (a second K̂ storage holds this one).
    pub fn consistent_multipliers(&mut self, s: &State, inputs: &StepInputs, rates: &HubRates) -> Result<Vec<f64>, SolverError> {
        let nd = self.model.n_dof();
        let nc = self.model.n_constraints();
        let phi_dd = self.constraint_acceleration(s, rates);
        if self.formed_at != s.frames {
            self.form_matrices(&s.frames);
        }
        if self.kkt_aux.is_none() {
            let order = self.pattern_order();
            let n = nd + nc;
            self.kkt_aux = Some(Box::new(SparseKkt::new(n, &order).map_err(|e| SolverError::step(s.t, e))?));
        }
        std::mem::swap(&mut self.kkt, &mut self.kkt_aux);
        let cscale = self.cscale;
        let result = (|| {
            self.residual(s, inputs, (1.0, 0.0, 0.0), true);
            let cs = self.cscale;
            for (r, a) in self.rhs[nd..].iter_mut().zip(&phi_dd) {
                *r = -cs * a;
            }
            self.kkt.as_mut().expect("K̂ storage").factorize().map_err(|e| SolverError::step(s.t, e))?;
            let x = self.solve()?;
            let lam = s.lam.iter().zip(&x[nd..]).map(|(l, d)| l + d).collect();
            self.give_back(x);
            Ok(lam)
        })();
        std::mem::swap(&mut self.kkt, &mut self.kkt_aux);
        self.cscale = cscale;
        result
    }

    /// Φ̈ along the step's motion at `s`: the relative coordinates on their quadratic path
    /// z + τ ż + ½ τ² z̈, the frames on their own kinematics (`Frame::predict`), the hub on `rates`.
    fn constraint_acceleration(&mut self, s: &State, rates: &HubRates) -> Vec<f64> {
        let nc = self.model.n_constraints();
        let mut values = [vec![0.0; nc], vec![0.0; nc], vec![0.0; nc]];
        let mut ends = std::mem::take(&mut self.ends);
        for (k, tau) in [-TAU, 0.0, TAU].into_iter().enumerate() {
            let z: Vec<f64> = s.z.iter().zip(&s.zd).zip(&s.zdd).map(|((z, v), a)| z + tau * v + 0.5 * tau * tau * a).collect();
            let mut frames = s.frames.clone();
            if tau != 0.0 {
                frames.iter_mut().for_each(|f| f.predict(tau));
            }
            let hub = rates.pose_at(s, tau);
            self.model.fill_ends(&z, &frames, &mut ends);
            for (i, v) in values[k].iter_mut().enumerate() {
                *v = self.model.row_value_at(i, &frames, &ends, &hub);
            }
        }
        self.ends = ends;
        (0..nc).map(|i| (values[0][i] - 2.0 * values[1][i] + values[2][i]) / (TAU * TAU)).collect()
    }
}

impl HubRates {
    /// The hub pose τ after the state's time on these rates.
    fn pose_at(&self, s: &State, tau: f64) -> HubPose {
        let psi = s.psi + tau * s.psi_rate + 0.5 * tau * tau * self.psi_acc;
        let theta = s.hub_theta + self.theta_rate * tau;
        HubPose::new(psi, s.pitch + tau * self.pitch_rate, s.precone, s.hub_x + self.x_rate * tau, crate::frame::rodrigues(&theta))
    }
}
