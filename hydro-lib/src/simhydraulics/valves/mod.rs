//! Valves.

pub mod directional_valves;
pub mod flow_control_valves;
pub mod pressure_control_valves;
pub mod valve_actuators;
