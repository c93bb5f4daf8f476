//! Mechanical Sensors and Sources.

mod ideal_angular_velocity_source;
mod ideal_force_sensor;
mod ideal_force_source;
mod ideal_rotational_motion_sensor;
mod ideal_torque_sensor;
mod ideal_torque_source;
mod ideal_translational_motion_sensor;
mod ideal_translational_velocity_source;

pub use ideal_angular_velocity_source::{
    IdealAngularVelocitySource, IdealAngularVelocitySourcePorts,
};
pub use ideal_force_sensor::{IdealForceSensor, IdealForceSensorPorts};
pub use ideal_force_source::{IdealForceSource, IdealForceSourcePorts};
pub use ideal_rotational_motion_sensor::{
    IdealRotationalMotionSensor, IdealRotationalMotionSensorPorts,
};
pub use ideal_torque_sensor::{IdealTorqueSensor, IdealTorqueSensorPorts};
pub use ideal_torque_source::{IdealTorqueSource, IdealTorqueSourcePorts};
pub use ideal_translational_motion_sensor::{
    IdealTranslationalMotionSensor, IdealTranslationalMotionSensorPorts,
};
pub use ideal_translational_velocity_source::{
    IdealTranslationalVelocitySource, IdealTranslationalVelocitySourcePorts,
};
