//! 3D Bernoulli-Euler beam: blade tables, cross sections and the 12-DOF element (pure numerics).

pub mod element;
pub mod openfast;
pub mod table;

pub use element::Section;
pub use table::{BladeTable, UniformBlade};
