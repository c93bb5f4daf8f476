//! Mechanisms.

mod gear_box;
mod lever;
mod wheel_and_axle;

pub use gear_box::*;
pub use lever::*;
pub use wheel_and_axle::*;
