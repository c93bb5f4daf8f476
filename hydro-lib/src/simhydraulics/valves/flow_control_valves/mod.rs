//! Flow Control Valves.

mod ball_valve;
mod needle_valve;
mod poppet_valve;
mod pressure_compensated_flow_control_valve;

pub use ball_valve::{BallValve, BallValvePorts};
pub use needle_valve::{NeedleValve, NeedleValvePorts};
pub use poppet_valve::{PoppetValve, PoppetValvePorts};
pub use pressure_compensated_flow_control_valve::{
    PressureCompensatedFlowControlValve, PressureCompensatedFlowControlValvePorts,
};
