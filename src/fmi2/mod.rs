//! FMI 2.0 co-simulation C ABI. This layer only marshals values, checks the calling sequence and maps
//! errors; the physics is all in `scene`.
//!
//! - `variables`: the single variable table (names, value references, units, ranges, bindings), the GUID.
//! - `instance`: one instance's behaviour, safe Rust.
//! - `abi`: the exported `fmi2*` functions (catch_unwind, null checks, state guard, logging).
//! - `state`: the state machine and the (de)serialized FMU state.
//! - `logging`: the importer's logger and the log categories.
//! - `resources`: fmuResourceLocation, blade-file resolution, the scene configuration.
//!
//! There is no global mutable state: everything lives in the instance.

pub mod abi;
pub mod instance;
pub mod logging;
pub mod resources;
pub mod state;
pub mod types;
pub mod variables;

/// The model identifier: the binary is `binaries/linux64/flexblade.so`.
pub const MODEL_IDENTIFIER: &str = "flexblade";

/// The FMU's version (the flexblade crate's).
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// The DefaultExperiment of the model description (Section 5: 0-30 s, output every 0.02 s).
pub const DEFAULT_EXPERIMENT: (f64, f64, f64) = (0.0, 30.0, 0.02);

pub use variables::{VARIABLES, guid};
