//! Mechanical Sensors and Sources.

mod ideal_force_sensor;
mod ideal_force_source;
mod ideal_translational_motion_sensor;
mod ideal_translational_velocity_source;

pub use ideal_force_sensor::{IdealForceSensor, IdealForceSensorPorts};
pub use ideal_force_source::{IdealForceSource, IdealForceSourcePorts};
pub use ideal_translational_motion_sensor::{
    IdealTranslationalMotionSensor, IdealTranslationalMotionSensorPorts,
};
pub use ideal_translational_velocity_source::{
    IdealTranslationalVelocitySource, IdealTranslationalVelocitySourcePorts,
};
