//! Flow Control Valves.

mod ball_valve;
mod needle_valve;
mod poppet_valve;
mod pressure_compensated_flow_control_valve;

pub use ball_valve::*;
pub use needle_valve::*;
pub use poppet_valve::*;
pub use pressure_compensated_flow_control_valve::*;
