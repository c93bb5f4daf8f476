//! Valve Actuators.

mod proportional_and_servo_valve_actuator;
mod three_position_valve_actuator;
mod two_position_valve_actuator;

pub use proportional_and_servo_valve_actuator::*;
pub use three_position_valve_actuator::*;
pub use two_position_valve_actuator::*;
