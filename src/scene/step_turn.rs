//! How far the rotor turns in one step, against where the step was measured to hold: issue 18's
//! fast rotation (12 rad/s, the spin-up and the tip pulse, 2 x 10 elements, 40 s, full and default
//! models; `examples/fast_rotation.rs`), measured 21 Dec 2026 after the frames took their velocities
//! and their twist rate as step means (`System::frame_velocities`, `System::root_spin_mean`):
//! - Newmark with α ≥ 0.01 holds up to 0.72 rad a step (Δt = 0.06 s), the edgewise vibration
//!   decaying (α = 0.01 at 0.48 and 0.6 rad, 0.02 at 0.72, 0.05 and 0.08 at 0.6-0.72); at α = 0 it
//!   failed at 33.8 s at 0.48 rad (and grows slowly at any step: `undamped`);
//! - generalized-α at ρ∞ = 0 holds up to 0.75 rad (Δt = 0.0625 s); at ρ∞ > 0, whose damping of the
//!   low modes is of third order in ωΔt, the edgewise vibration grows slowly on several
//!   substructures from about 0.1 rad a step: at ρ∞ = 0.3, 0.5 and 0.852 by 20-45 % over 75 s at
//!   0.24 rad (Δt = 0.02 s), 3.6 % at 0.12 rad (0.852), 65-100 % over 35 s at 0.48 rad (0.5-0.9);
//!   one substructure held at 0.24 rad (ρ∞ = 0.852). The growth comes with the outer frames'
//!   updates (frames never updated held too); its cause is not found (docs/method.md);
//! - at 0.96 rad a step (Δt = 0.08 s) every setting measured, α = 0.08-0.3 and ρ∞ = 0, whirled
//!   edgewise to 9-27 m by 40 s after seeming to decay.
//!
//! At lower speed a longer turn can hold: the stability map's Section 5 scene at twice its speed
//! (3.2 rad/s) runs at 0.64 rad a step (Δt = 0.2 s) within 5 % with α = 0.05-0.15 (docs/study.md).
//! The rules below are the fast scene's, so they may warn where a slower scene would hold.

use super::config::{Integrator, SceneConfig};

/// Rotor turn per step, rad, beyond which a step with no numerical damping was measured unstable.
pub const MAX_TURN: f64 = 0.3;
/// Rotor turn per step, rad, up to which Newmark with α ≥ `MIN_ALPHA` and generalized-α at ρ∞ = 0
/// were measured to hold; beyond 0.75 none did.
pub const MAX_DAMPED_TURN: f64 = 0.75;
/// Rotor turn per step, rad, beyond which generalized-α with ρ∞ > 0 was measured to grow on several
/// substructures.
pub const MAX_GA_TURN: f64 = 0.1;
/// The least Newmark α measured to hold up to `MAX_DAMPED_TURN`.
const MIN_ALPHA: f64 = 0.01;

/// The turn per step up to which the configuration was measured to hold, rad.
fn holds_to(cfg: &SceneConfig) -> f64 {
    match cfg.integrator {
        Integrator::Newmark if cfg.alpha >= MIN_ALPHA => MAX_DAMPED_TURN,
        Integrator::Newmark => MAX_TURN,
        Integrator::GeneralizedAlpha if cfg.rho_inf <= 1e-12 => MAX_DAMPED_TURN,
        Integrator::GeneralizedAlpha if cfg.substructures > 1 => MAX_GA_TURN,
        Integrator::GeneralizedAlpha => MAX_TURN,
    }
}

/// The reason a step may fail or go wrong at rotor speed `omega` (rad/s): the rotor turns further a
/// step than the configuration was measured to hold (`holds_to`).
pub fn note(cfg: &SceneConfig, omega: f64) -> Option<String> {
    let turn = omega.abs() * cfg.dt;
    let limit = holds_to(cfg);
    if turn <= limit {
        return None;
    }
    let turn_text = format!("the rotor turns {turn:.2} rad a step (rotor speed {:.3} rad/s, dt {} s)", omega.abs(), cfg.dt);
    let measured = if turn > MAX_DAMPED_TURN {
        format!("beyond {MAX_DAMPED_TURN} rad a step no numerical damping was measured to hold at high speed (issue 18's fast rotation, 12 rad/s, whirls edgewise to 9-27 m at 0.96 rad a step, alpha = 0.08-0.3 and rho_inf = 0 included; the stability map's 3.2 rad/s scene holds at 0.64 rad a step with alpha 0.05-0.15)")
    } else if limit == MAX_GA_TURN {
        format!("beyond {MAX_GA_TURN} rad a step generalized-alpha with rho_inf > 0 was measured to grow an edgewise vibration slowly on several substructures (issue 18's fast rotation: by 20-45 % over 75 s at 0.24 rad a step with rho_inf = 0.3-0.852, 3.6 % at 0.12 rad; one substructure held)")
    } else {
        format!("beyond {MAX_TURN} rad a step, steps without numerical damping were measured unstable at high speed (issue 18's fast rotation failed at 33.8 s at 0.48 rad a step with alpha = 0)")
    };
    let own = if turn <= MAX_DAMPED_TURN { format!(", or at most {limit} rad (dt <= {:.4} s) with this damping", limit / omega.abs()) } else { String::new() };
    Some(format!(
        "{turn_text}: {measured}; keep dt at most {MAX_DAMPED_TURN} rad over the highest rotor speed (here dt <= {:.4} s) with alpha >= {MIN_ALPHA} (integrator 0) or rho_inf = 0 (integrator 1){own}",
        MAX_DAMPED_TURN / omega.abs()
    ))
}
