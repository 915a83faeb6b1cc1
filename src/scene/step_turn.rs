//! How far the rotor turns in one step, against where the step was measured to hold. At high rotor
//! speed a long step with little numerical damping goes unstable (issue 18's fast rotation, 12 rad/s,
//! the full model, 2 x 10 elements, 40 s; docs/method.md):
//! - up to Δt = 0.02 s, 0.24 rad a step, every setting runs;
//! - at 0.04 s, 0.48 rad a step, Newmark with α = 0.08-0.3 and generalized-α with ρ∞ = 0 run, the
//!   edgewise ringing decaying (since the frames take their velocities as step means,
//!   `System::frame_velocities`; before, α = 0.08 failed at 21.9 s); Newmark with α = 0.05 and
//!   generalized-α with ρ∞ = 0.3-0.852 grow an edgewise whirl (0.4-2.3 m by 40 s), ρ∞ = 0.9 fails;
//! - from 0.05 s (0.6 rad a step) on, α = 0.08 grows (2.8 m); at 0.08 s (0.96 rad) every setting
//!   measured, α = 0.3 and ρ∞ = 0 included, whirls to 9-20 m edgewise.
//!
//! At lower speed a longer turn can hold: the stability map's Section 5 scene at twice its speed
//! (3.2 rad/s) runs at 0.64 rad a step (Δt = 0.2 s) within 5 % with α = 0.05-0.15 (docs/study.md).
//! The rule below is the fast scene's, so it may warn where a slower scene would hold.
//!
//! The cause of what is left is not found, so the scene says so when it runs there.

use super::config::{Integrator, SceneConfig};

/// Rotor turn per step, rad, beyond which a step was measured unstable with little numerical damping.
pub const MAX_TURN: f64 = 0.3;
/// Rotor turn per step, rad, beyond which no setting was measured to hold.
pub const MAX_DAMPED_TURN: f64 = 0.5;
/// The turn per step measured stable with every setting, rad (the fast rotation at Δt = 0.02 s).
const SAFE_TURN: f64 = 0.24;
/// The turn per step measured stable with the damping of `damped_enough`, rad (Δt = 0.04 s).
const DAMPED_TURN: f64 = 0.48;

/// Whether the configuration's numerical damping is among those measured to hold up to
/// `MAX_DAMPED_TURN` (Newmark with α ≥ 0.08, generalized-α with ρ∞ = 0).
fn damped_enough(cfg: &SceneConfig) -> bool {
    match cfg.integrator {
        Integrator::Newmark => cfg.alpha >= 0.08,
        Integrator::GeneralizedAlpha => cfg.rho_inf <= 1e-12,
    }
}

/// The reason a step may fail or go wrong at rotor speed `omega` (rad/s): the rotor turns more than
/// `MAX_TURN` a step and the damping is not one measured to hold there, or more than
/// `MAX_DAMPED_TURN`, where none was.
pub fn note(cfg: &SceneConfig, omega: f64) -> Option<String> {
    let turn = omega.abs() * cfg.dt;
    if turn <= MAX_TURN || (turn <= MAX_DAMPED_TURN && damped_enough(cfg)) {
        return None;
    }
    let turn_text = format!("the rotor turns {turn:.2} rad a step (rotor speed {:.3} rad/s, dt {} s)", omega.abs(), cfg.dt);
    let measured = if turn > MAX_DAMPED_TURN {
        format!("beyond {MAX_DAMPED_TURN} rad a step no numerical damping was measured to hold at high speed (issue 18's fast rotation, 12 rad/s, grows an edgewise whirl of 9-20 m at 0.96 rad a step, alpha = 0.3 and rho_inf = 0 included; the stability map's 3.2 rad/s scene holds at 0.64 rad a step with alpha 0.05-0.15)")
    } else {
        format!("beyond {MAX_TURN} rad a step a long step at high speed was measured unstable with this little numerical damping (issue 18's fast rotation grows an edgewise whirl at 0.48 rad a step with alpha = 0.05 and rho_inf = 0.3-0.9, runs at 0.24)")
    };
    Some(format!(
        "{turn_text}: {measured}; keep dt at most {SAFE_TURN} rad over the highest rotor speed (here dt <= {:.4} s), or at most {DAMPED_TURN} rad (dt <= {:.4} s) with alpha >= 0.08 (integrator 0) or rho_inf = 0 (integrator 1)",
        SAFE_TURN / omega.abs(),
        DAMPED_TURN / omega.abs()
    ))
}
