//! hydro-core: the runtime of hydro.
//!
//! Network assembly, the IDA-class DAE solver, events, fluids, lookup
//! tables, signal sources and results. It never depends on syn or on the
//! macro crate: the `component!` compiler emits code against the contract in
//! [`component`], and everything here runs that code.

pub mod component;
pub mod dae;
pub mod fluid;
mod matching;
pub mod math;
pub mod network;
pub mod param;
pub mod plot;
pub mod results;
pub mod signal;
pub mod table;
pub mod test_models;
