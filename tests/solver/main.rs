//! The solver's integration tests in one crate (one build and one link instead of one per file), a
//! module per subject, and `unit`: the library's unit tests, a module per source file, kept here so
//! that the library is compiled once rather than again in test mode. `tests/no_alloc.rs` stays apart,
//! since its counting global allocator would count the other tests' allocations.

mod bad_input;
mod cantilever;
mod cms;
mod cms_auto;
mod constraint_rows;
mod coupling;
mod energy;
mod factor_reuse;
mod fixed_free_rank;
mod generalized_alpha;
mod hub;
mod hub_inertia;
mod hub_motion;
mod large_deflection;
mod load_stations;
mod modes_speed;
mod openfast;
mod paper_blade;
mod pitch;
mod reference;
mod robustness;
mod root_loads;
mod rotating_frequencies;
mod rotation;
mod rotor;
mod scaling;
mod section5;
mod spin;
mod step_turn;
mod nrel5mw_modes;
mod unit;
