//! The FMU's shared library: the `#[no_mangle]` entry points of the flexblade crate (the fmi2
//! functions of `flexblade::fmi2::abi` and the BEM kernel of `flexblade::aero::abi`), which a
//! cdylib exports from its dependencies. Nothing else lives here.
pub use flexblade::aero::abi::*;
pub use flexblade::fmi2::abi::*;
