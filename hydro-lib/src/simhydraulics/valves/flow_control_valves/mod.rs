//! Flow Control Valves.

mod ball_valve;
mod needle_valve;
mod poppet_valve;

pub use ball_valve::{BallValve, BallValvePorts};
pub use needle_valve::{NeedleValve, NeedleValvePorts};
pub use poppet_valve::{PoppetValve, PoppetValvePorts};
