//! A configured simulation: blade, root joint, loads and outputs (Section 5 as the default).

pub mod config;
pub mod outputs;

pub use config::{BladeSource, Inputs, RootJoint, SceneConfig, SceneLoad};
pub use outputs::{FrameOutput, Outputs};

use crate::error::SolverError;

/// A simulation scene. Cloning it is a complete FMU state.
#[derive(Debug, Clone)]
pub struct Scene {
    cfg: SceneConfig,
}

impl Scene {
    /// Builds the model and its initial state; every parameter is checked first.
    pub fn new(cfg: &SceneConfig) -> Result<Scene, SolverError> {
        cfg.validate()?;
        todo!("scene construction")
    }
    pub fn config(&self) -> &SceneConfig { &self.cfg }
    pub fn time(&self) -> f64 { todo!() }
    /// Number of generalized coordinates integrated, without the multipliers.
    pub fn n_dof(&self) -> usize { todo!() }
    /// Advances by `h` > 0 in ceil(h/dt − 1e-9) equal substeps, landing exactly on time() + h.
    /// Forces and torque are held over the step; the prescribed rotor speed goes linearly from
    /// its previous value to `inputs.rotor_speed_in`. On error the scene is left unchanged.
    pub fn advance(&mut self, _h: f64, _inputs: &Inputs) -> Result<(), SolverError> { todo!() }
    pub fn outputs(&self) -> Outputs { todo!() }
    /// The complete dynamic state as numbers (for FMU state serialization).
    pub fn state_vector(&self) -> Vec<f64> { todo!() }
    /// Restores a state produced by `state_vector` of a scene with the same configuration.
    pub fn set_state_vector(&mut self, _v: &[f64]) -> Result<(), SolverError> { todo!() }
    /// Takes the informational messages gathered since the last call (for the importer's logger).
    pub fn take_messages(&mut self) -> Vec<String> { Vec::new() }
}
