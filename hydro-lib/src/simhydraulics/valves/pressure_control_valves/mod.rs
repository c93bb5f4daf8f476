//! Pressure Control Valves.

mod pressure_reducing_valve;
mod pressure_relief_valve;

pub use pressure_reducing_valve::{PressureReducingValve, PressureReducingValvePorts};
pub use pressure_relief_valve::{PressureReliefValve, PressureReliefValvePorts};
