//! Accumulators.

mod gas_charged_accumulator;
mod spring_loaded_accumulator;

pub use gas_charged_accumulator::{GasChargedAccumulator, GasChargedAccumulatorPorts};
pub use spring_loaded_accumulator::{SpringLoadedAccumulator, SpringLoadedAccumulatorPorts};
