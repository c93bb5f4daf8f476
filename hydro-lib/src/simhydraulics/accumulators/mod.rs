//! Accumulators.

mod gas_charged_accumulator;
mod spring_loaded_accumulator;

pub use gas_charged_accumulator::*;
pub use spring_loaded_accumulator::*;
