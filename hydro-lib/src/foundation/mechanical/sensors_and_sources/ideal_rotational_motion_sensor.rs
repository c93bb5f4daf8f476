//! Ideal Rotational Motion Sensor (Foundation/Mechanical/Mechanical Sensors and Sources).
//!
//! ```text
//! W = ω_R − ω_C,   dA/dt = ω_R − ω_C,   A(0) = initial angle;  no torque drawn
//! ```
//! Positive direction R → C.

use crate::foundation::mechanical::templates::motion_sensor;

motion_sensor!(
    "Ideal Rotational Motion Sensor: relative angular velocity and angle as signals.",
    IdealRotationalMotionSensor,
    rotational,
    w,
    t,
    "N*m",
    W,
    A,
    "rad/s",
    "rad"
);
