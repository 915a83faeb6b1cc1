//! How far the rotor turns in one step, against where the step was measured to stay stable. At high
//! rotor speed with little numerical damping a long step goes unstable (issue 18's fast rotation,
//! 12 rad/s: Newmark at α = 0.08 and generalized-α at ρ∞ = 0.5-0.9 fail from Δt = 0.04 s, 0.48 rad a
//! step, the edgewise deflection growing without oscillating until Newton fails; at 0.02 s, 0.24 rad a
//! step, every setting runs; α = 0.3 and ρ∞ = 0 run every step of the map up to 0.2 s, 2.4 rad a step;
//! docs/method.md). The cause is not found, so the scene says so when it runs there.

use super::config::{Integrator, SceneConfig};

/// Rotor turn per step, rad, beyond which a step was measured unstable with little numerical damping.
pub const MAX_TURN: f64 = 0.3;
/// The turn per step measured stable there, rad (the fast rotation at Δt = 0.02 s).
const SAFE_TURN: f64 = 0.24;

/// Whether the configuration's numerical damping is among those measured stable at long steps
/// (Newmark with α ≥ 0.3, generalized-α with ρ∞ = 0).
fn strongly_damped(cfg: &SceneConfig) -> bool {
    match cfg.integrator {
        Integrator::Newmark => cfg.alpha >= 0.3,
        Integrator::GeneralizedAlpha => cfg.rho_inf <= 1e-12,
    }
}

/// The reason a step may fail at rotor speed `omega` (rad/s), if the rotor turns more than `MAX_TURN`
/// a step and the damping is not one measured to hold there.
pub fn note(cfg: &SceneConfig, omega: f64) -> Option<String> {
    let turn = omega.abs() * cfg.dt;
    (turn > MAX_TURN && !strongly_damped(cfg)).then(|| {
        format!(
            "the rotor turns {turn:.2} rad a step (rotor speed {:.3} rad/s, dt {} s): beyond {MAX_TURN} rad a step a long step at high speed was measured unstable with this little numerical damping (issue 18's fast rotation fails at 0.48 rad a step with alpha = 0.08 and rho_inf = 0.5-0.9, runs at 0.24); keep dt at most {SAFE_TURN} rad over the highest rotor speed (here dt <= {:.4} s), or set alpha >= 0.3 (integrator 0) or rho_inf = 0 (integrator 1)",
            omega.abs(),
            cfg.dt,
            SAFE_TURN / omega.abs()
        )
    })
}
