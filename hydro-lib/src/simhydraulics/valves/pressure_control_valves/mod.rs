//! Pressure Control Valves.

mod pressure_relief_valve;

pub use pressure_relief_valve::{PressureReliefValve, PressureReliefValvePorts};
