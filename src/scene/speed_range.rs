//! Watching the rotor speed against the range where the reduced model's constant modes hold
//! (`cms::speed`): the modes are built once, at `modes_omega`, before a driven speed is known, and a
//! scene that runs far from that speed gets a reduced model that is stiffer than the FE model it
//! stands for (issue 18: modes built at 1.6 rad/s put the first flap frequency 5.8 % high at 12 rad/s).
//! After every step the speed is compared with the interval already known to be accurate; beyond it
//! the estimate is evaluated further out (and the edge found by bisection when it fails), so that a
//! scene that stays near its modes' speed pays for a few evaluations at most (0.5 ms each for the
//! paper's blade). A warning is logged once, when the speed first leaves the accurate range, and a
//! step that fails out there says so.

use super::Scene;
use crate::assembly::HubPose;
use crate::cms::speed::SpeedCheck;
use crate::frame::Frame;

/// Relative accuracy asked of the reduced model's fixed-base frequencies.
pub const TOLERANCE: f64 = 1e-2;
/// How many of the lowest flexible fixed-base modes are judged (and those below 3 Ω, `cms::speed`).
pub const MODES: usize = 4;

/// The estimator with what is known of its range so far.
#[derive(Debug, Clone)]
pub struct SpeedWatch {
    check: SpeedCheck,
    frames: Vec<Frame>,
    hub: HubPose,
    /// The speed the modes were built at, rad/s.
    pub modes_omega: f64,
    /// Speeds known to meet `TOLERANCE` (an interval around `modes_omega`), rad/s.
    pub good: (f64, f64),
    /// The first speeds known to miss it, below and above, rad/s.
    pub bad: (Option<f64>, Option<f64>),
    /// The accuracy the range is judged at: `TOLERANCE`, or for `modes = "auto"` (which chooses its
    /// modes for the outputs, not for every frequency) twice the estimate at its own speed if larger.
    tolerance: f64,
    /// Whether the modes were chosen by `modes = "auto"`.
    auto: bool,
    /// The error at the modes' own speed when it misses `TOLERANCE` already (said when the scene is
    /// built): then no speed is accurate and nothing is watched; a failing step names it instead.
    own_error: Option<f64>,
    warned: bool,
    /// How many estimates were evaluated (each a reduced modal analysis and a few dense solves).
    pub estimates: std::cell::Cell<usize>,
}

/// What a watch has learnt of its range as the scene ran (part of `Snapshot`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Learnt {
    good: (f64, f64),
    bad: (Option<f64>, Option<f64>),
    warned: bool,
}

impl SpeedWatch {
    pub fn learnt(&self) -> Learnt {
        Learnt { good: self.good, bad: self.bad, warned: self.warned }
    }

    pub fn set_learnt(&mut self, l: Learnt) {
        (self.good, self.bad, self.warned) = (l.good, l.bad, l.warned);
    }

    pub fn new(check: SpeedCheck, frames: Vec<Frame>, hub: HubPose, modes_omega: f64, auto: bool) -> Self {
        SpeedWatch { check, frames, hub, modes_omega, good: (modes_omega, modes_omega), bad: (None, None), tolerance: TOLERANCE, auto, own_error: None, warned: false, estimates: std::cell::Cell::new(0) }
    }

    /// The estimate at the modes' own speed: a message when the basis misses the tolerance even there.
    /// `modes = "auto"` meets its own tolerance in the outputs (tip x̄1, root F1) and may leave modes
    /// that do not load them (edgewise, torsional) inexact: no message, and the range is judged
    /// against twice its own estimate (with an estimate of 50 % or more, nothing is watched).
    pub fn at_own_speed(&mut self, scene: &Scene) -> Option<String> {
        self.estimates.set(self.estimates.get() + 1);
        let e = self.check.error_at(&scene.sys.model, &self.frames, &self.hub, self.modes_omega, scene.cfg.geometric_stiffness).ok()?;
        if self.auto {
            self.tolerance = TOLERANCE.max(2.0 * e);
            return None;
        }
        (e > TOLERANCE).then(|| {
            // No speed is accurate: probing for a range (and bisecting its edges) found nothing to
            // say, at the cost of 17 modal analyses of the full FE model for the paper's fixed-free
            // model of Section 5, three times its 30 s of stepping.
            self.warned = true;
            self.own_error = Some(e);
            format!(
                "warning: at modes_omega = {:.3} rad/s itself the reduced model's {MODES} lowest fixed-base frequencies and those below 3 times that speed are {}: keep more modes (modes, modes = auto)",
                self.modes_omega,
                self.off_by(e)
            )
        })
    }

    /// "up to x % off the full FE model's (tolerance 1 %)", "estimated" where the error is.
    fn off_by(&self, e: f64) -> String {
        format!("{}up to {:.2} % off the full FE model's (tolerance {:.0} %)", if self.check.is_exact() { "" } else { "estimated " }, 100.0 * e, 100.0 * TOLERANCE)
    }

    /// How far beyond the known range a speed may lie and still count as in it, rad/s: 1e-3 of
    /// modes_omega (or of 1 rad/s). Before the first step the range is the point modes_omega, and a
    /// speed equal to it give or take round-off was blamed for a failed first step ("1.190 rad/s is
    /// outside [1.190, 1.190]", the turbine at 10 m/s); a round-off excess no longer probes the range
    /// either.
    fn margin(&self) -> f64 {
        1e-3 * self.modes_omega.abs().max(1.0)
    }

    /// Whether a speed lies outside the known range by more than `margin`.
    fn outside(&self, omega: f64) -> bool {
        omega > self.good.1 + self.margin() || omega < self.good.0 - self.margin()
    }

    fn meets(&self, scene: &Scene, omega: f64) -> bool {
        let model = &scene.sys.model;
        self.estimates.set(self.estimates.get() + 1);
        self.check.error_at(model, &self.frames, &self.hub, omega, scene.cfg.geometric_stiffness).is_ok_and(|e| e <= self.tolerance)
    }

    /// The range's new edge on one side, from its good edge out to `target`: the target if it meets
    /// the tolerance, else the edge found between them and the first speed known to miss.
    fn probe(&self, scene: &Scene, good: f64, target: f64) -> (f64, Option<f64>) {
        if self.meets(scene, target) {
            (target, None)
        } else {
            let (g, b) = self.edge(scene, good, target);
            (g, Some(b))
        }
    }

    /// The range's edge between a good and a bad speed, by bisection to 1 % of the interval.
    fn edge(&self, scene: &Scene, mut good: f64, mut bad: f64) -> (f64, f64) {
        for _ in 0..7 {
            let mid = 0.5 * (good + bad);
            if self.meets(scene, mid) { good = mid } else { bad = mid }
        }
        (good, bad)
    }
}

impl Scene {
    /// The estimated largest relative error of the reduced model's `MODES` lowest flexible fixed-base
    /// frequencies against the full FE model's at rotor speed Ω (`cms::speed`), in the undeformed
    /// configuration; None for a full FE model.
    pub fn reduced_frequency_error(&self, omega: f64) -> Option<Result<f64, String>> {
        self.speed.as_ref().map(|w| w.check.error_at(&self.sys.model, &w.frames, &w.hub, omega, self.cfg.geometric_stiffness))
    }

    /// How many estimates the speed watch has evaluated since the scene was built (None for a full FE
    /// model): a few per run, whatever the speed does.
    pub fn speed_estimates(&self) -> Option<usize> {
        self.speed.as_ref().map(|w| w.estimates.get())
    }

    /// The rotor speeds known so far to keep the reduced model within `TOLERANCE` (checked as the
    /// scene runs), rad/s; None for a full FE model.
    pub fn accurate_speeds(&self) -> Option<(f64, f64)> {
        self.speed.as_ref().map(|w| w.good)
    }

    /// Widens what is known of the reduced model's accurate speed range to cover |`omega`| (the rotor
    /// speed, rad/s), and logs a warning the first time it lies outside. Nothing for a full FE model.
    pub(super) fn check_speed(&mut self, omega: f64) {
        let Some(mut w) = self.speed.take() else { return };
        if w.tolerance >= 1.0 || w.own_error.is_some() {
            self.speed = Some(w);
            return;
        }
        let omega = omega.abs();
        // Once an edge is known on a side (good and bad within 1 % of the interval), that side is not
        // probed again: a speed between them kept probing below the known bad speed, and bisecting
        // anew, at every step (issue 18's soft-torsion blade: 8 estimates a step over its speed-up).
        if omega > w.good.1 + w.margin() && w.bad.1.is_none() {
            // Probe beyond the speed, so that a slowly rising speed does not probe at every step.
            let target = (1.25 * omega).max(omega + 0.1 * w.modes_omega.max(1.0));
            (w.good.1, w.bad.1) = w.probe(self, w.good.1, target);
        }
        if omega < w.good.0 - w.margin() && w.bad.0.is_none() {
            let target = (0.8 * omega - 0.1 * w.modes_omega.max(1.0)).max(0.0);
            (w.good.0, w.bad.0) = w.probe(self, w.good.0, target);
        }
        if !w.warned && w.outside(omega) {
            w.warned = true;
            self.messages.push(format!("warning: {}", w.note(omega)));
        }
        self.speed = Some(w);
    }

    /// Why a step may fail or be inaccurate at this rotor speed, if it lies outside the reduced
    /// model's accurate range.
    pub(super) fn speed_note(&self, omega: f64) -> Option<String> {
        let w = self.speed.as_ref()?;
        if let Some(e) = w.own_error {
            return Some(format!(
                "the reduced model's {MODES} lowest fixed-base frequencies and those below 3 times the speed are {} even at modes_omega = {:.3} rad/s: keep more modes (modes, modes = auto) or use the full FE model (reduction = 0)",
                w.off_by(e),
                w.modes_omega
            ));
        }
        (w.tolerance < 1.0 && w.outside(omega.abs())).then(|| w.note(omega.abs()))
    }
}

impl SpeedWatch {
    fn note(&self, omega: f64) -> String {
        let range = match self.bad {
            (None, None) => format!("[{:.3}, {:.3}] rad/s", self.good.0, self.good.1),
            (lo, hi) => format!("{} to {} rad/s", lo.map_or("0".to_string(), |_| format!("{:.3}", self.good.0)), hi.map_or("beyond".to_string(), |_| format!("{:.3}", self.good.1))),
        };
        format!(
            "the rotor speed {omega:.3} rad/s is outside the range where the reduced model's modes, built at modes_omega = {:.3} rad/s, keep its {MODES} lowest fixed-base frequencies and those below 3 times the speed within {:.0} % of the full FE model's ({range}); set modes_omega near {omega:.3} rad/s, or keep more modes (modes, modes = auto) if the error is the basis's at any speed",
            self.modes_omega,
            100.0 * self.tolerance
        )
    }
}
