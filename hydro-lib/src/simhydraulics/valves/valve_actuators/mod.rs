//! Valve Actuators.

mod proportional_and_servo_valve_actuator;
mod three_position_valve_actuator;
mod two_position_valve_actuator;

pub use proportional_and_servo_valve_actuator::{
    ProportionalAndServoValveActuator, ProportionalAndServoValveActuatorPorts,
};
pub use three_position_valve_actuator::{
    ThreePositionValveActuator, ThreePositionValveActuatorPorts,
};
pub use two_position_valve_actuator::{TwoPositionValveActuator, TwoPositionValveActuatorPorts};
