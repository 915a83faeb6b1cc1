//! A turning rotor without numerical damping. The trapezoidal rule (Newmark α = 0, generalized-α
//! ρ∞ = 1) conserves energy only for a linear model, and this one's frames and joints are not
//! conservative at second order (docs/method.md, energy at α = 0), so nothing bounds a slow growth.
//! Measured on issue 18's fast-rotation blade (2 x 10 elements, Δt = 5e-3 s, the spin-up ramp and
//! the 2 kN pulse; `examples/fast_rotation.rs`): the edgewise vibration grows slowly and Newton
//! fails, the full model after 548 s at 1.6 rad/s, 463 s at 2, 239 s at 4, 162 s at 8 and 234 s at
//! 12; the default model after 157 s at 8 rad/s and 86 s at 12 (it ran 600 s at 1.6-2 and 300 s at
//! 4). Newmark α = 0.02 ran the default model 300 s at 12 rad/s and the full one 600 s at 1.6, the
//! vibration decaying. Generalized-α damps little at low frequency (its damping is of third order in
//! ωΔt): at ρ∞ = 0.96 the default model failed after 240 s at 12 rad/s; at ρ∞ = 0.852 and 0.5 it
//! ran 300 s, the edgewise vibration growing by 2-3 %.

use super::config::{Integrator, SceneConfig};

/// Rotor speed, rad/s, from which the note is given: below the lowest speed measured to fail.
pub const SPEED: f64 = 1.5;

/// Generalized-α's ρ∞ above which the note is given (0.96 failed, 0.852 held).
pub const MAX_RHO_INF: f64 = 0.9;

/// Whether the configuration has no numerical damping (Newmark) or too little (generalized-α).
fn undamped(cfg: &SceneConfig) -> bool {
    match cfg.integrator {
        Integrator::Newmark => cfg.alpha == 0.0,
        Integrator::GeneralizedAlpha => cfg.rho_inf > MAX_RHO_INF,
    }
}

/// The reason a long run may grow and fail at rotor speed `omega` (rad/s) with no or little
/// numerical damping; none with more or below `SPEED`.
pub fn note(cfg: &SceneConfig, omega: f64) -> Option<String> {
    if !undamped(cfg) || omega.abs() < SPEED {
        return None;
    }
    Some(format!(
        "the rotor turns at {:.3} rad/s without numerical damping (alpha = 0 with integrator 0, or rho_inf > {MAX_RHO_INF} with integrator 1): this model is not conservative at second order, and on issue 18's rotating blade (2 x 10 elements, dt 0.005 s) an undamped run's edgewise vibration grew slowly until Newton failed, after 86-548 s at 1.6-12 rad/s (the default model after 86 s at 12 rad/s; with rho_inf = 0.96 after 240 s); for runs longer than about a minute set alpha >= 0.02 (integrator 0; held 300-600 s there, the vibration decaying) or rho_inf <= 0.852 (integrator 1; held 300 s, the vibration growing by 2-3 %)",
        omega.abs()
    ))
}
