//! Directional Valves.

mod check_valve;
mod four_way_directional_valve;
mod pilot_operated_check_valve;
mod shuttle_valve;
mod spool_valve;
mod three_way_directional_valve;
mod two_way_directional_valve;

pub use check_valve::{CheckValve, CheckValvePorts};
pub use four_way_directional_valve::{FourWayDirectionalValve, FourWayDirectionalValvePorts};
pub use pilot_operated_check_valve::{PilotOperatedCheckValve, PilotOperatedCheckValvePorts};
pub use shuttle_valve::{ShuttleValve, ShuttleValvePorts};
pub use three_way_directional_valve::{ThreeWayDirectionalValve, ThreeWayDirectionalValvePorts};
pub use two_way_directional_valve::{TwoWayDirectionalValve, TwoWayDirectionalValvePorts};
