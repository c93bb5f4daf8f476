//! Directional Valves.

mod check_valve;
mod pilot_operated_check_valve;
mod shuttle_valve;

pub use check_valve::{CheckValve, CheckValvePorts};
pub use pilot_operated_check_valve::{PilotOperatedCheckValve, PilotOperatedCheckValvePorts};
pub use shuttle_valve::{ShuttleValve, ShuttleValvePorts};
