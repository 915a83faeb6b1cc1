//! The library's unit tests, a module per source file: kept out of the library so that `cargo test`
//! compiles the library once, not a second time in test mode (issue 21).

mod aero;
mod beam_element;
mod beam_table;
mod cms_nodal;
mod dense;
mod fmi2_abi;
mod fmi2_instance;
mod fmi2_logging;
mod fmi2_resources;
mod fmi2_state;
mod fmi2_variables;
mod frame;
mod linsolve;
mod loads;
mod newmark;
mod profile;
mod profile_simd;
mod rotvec;
mod station;
mod station_block;
mod substructure;
