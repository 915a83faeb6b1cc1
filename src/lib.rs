//! flexblade: a flexible wind-turbine-blade solver after Holm-Jørgensen & Nielsen,
//! "A component mode synthesis algorithm for multibody dynamics of wind turbines",
//! shipped as an FMI 2.0 co-simulation FMU.
//!
//! The numerics (`beam`, `frame`, `substructure`, `assembly`, `newmark`, `scene`) never see FMI;
//! `fmi2` only marshals, checks the calling sequence and maps errors.

pub mod aero;
pub mod analysis;
pub mod assembly;
pub mod beam;
pub mod cms;
pub mod dense;
pub mod dynamics;
pub mod error;
pub mod fmi2;
pub mod frame;
pub mod linsolve;
pub mod loads;
pub mod modal;
pub mod newmark;
pub mod profile;
pub mod rotvec;
pub mod scene;
pub mod station;
pub mod station_block;
pub mod substructure;

pub use error::SolverError;
pub use scene::{Inputs, Outputs, Scene, SceneConfig};
