//! Pressure Control Valves.

mod pressure_reducing_valve;
mod pressure_relief_valve;

pub use pressure_reducing_valve::*;
pub use pressure_relief_valve::*;
