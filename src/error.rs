//! Errors of the solver core. They carry a human-readable reason; the FMI layer logs it verbatim.

use std::fmt;

/// The message a caught panic carries (its `&str` or `String` payload; empty otherwise), for the C
/// entry points that turn a panic into an error status (`fmi2::abi`, `aero::abi`).
pub fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>().map(|s| s.to_string()).or_else(|| p.downcast_ref::<String>().cloned()).unwrap_or_default()
}

/// Every way a configuration, a blade table or a time step can fail.
#[derive(Debug, Clone, PartialEq)]
pub enum SolverError {
    /// A configuration parameter is outside its allowed range.
    Parameter { name: String, reason: String },
    /// A blade table could not be read or parsed.
    Blade(String),
    /// A time step failed (Newton not converged, non-finite state, constraint or frame drift).
    Step { time: f64, reason: String },
    /// A serialized state could not be restored.
    State(String),
}

impl SolverError {
    pub fn param(name: &str, reason: impl Into<String>) -> Self {
        SolverError::Parameter { name: name.to_string(), reason: reason.into() }
    }
    pub fn step(time: f64, reason: impl Into<String>) -> Self {
        SolverError::Step { time, reason: reason.into() }
    }
}

impl fmt::Display for SolverError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolverError::Parameter { name, reason } => write!(f, "parameter '{name}': {reason}"),
            SolverError::Blade(msg) => write!(f, "blade table: {msg}"),
            SolverError::Step { time, reason } => write!(f, "step failed at t = {time:.6} s: {reason}"),
            SolverError::State(msg) => write!(f, "FMU state: {msg}"),
        }
    }
}

impl std::error::Error for SolverError {}
