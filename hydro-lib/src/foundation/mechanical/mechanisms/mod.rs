//! Mechanisms.

mod gear_box;
mod lever;
mod wheel_and_axle;

pub use gear_box::{GearBox, GearBoxPorts};
pub use lever::{Lever, LeverPorts};
pub use wheel_and_axle::{WheelAndAxle, WheelAndAxlePorts};
