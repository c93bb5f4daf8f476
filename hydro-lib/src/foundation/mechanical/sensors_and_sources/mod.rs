//! Mechanical Sensors and Sources.

mod ideal_angular_velocity_source;
mod ideal_force_sensor;
mod ideal_force_source;
mod ideal_rotational_motion_sensor;
mod ideal_torque_sensor;
mod ideal_torque_source;
mod ideal_translational_motion_sensor;
mod ideal_translational_velocity_source;

pub use ideal_angular_velocity_source::*;
pub use ideal_force_sensor::*;
pub use ideal_force_source::*;
pub use ideal_rotational_motion_sensor::*;
pub use ideal_torque_sensor::*;
pub use ideal_torque_source::*;
pub use ideal_translational_motion_sensor::*;
pub use ideal_translational_velocity_source::*;
