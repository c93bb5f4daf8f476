//! Ideal Rotational Motion Sensor (Foundation/Mechanical/Mechanical Sensors and Sources).
//!
//! ```text
//! W = ω_R − ω_C,   dA/dt = ω_R − ω_C,   A(0) = initial angle;  no torque drawn
//! ```
//! Positive direction R → C.

use crate::foundation::domains::Rotational;
use crate::foundation::mechanical::templates::motion_sensor;

motion_sensor!(
    doc: "Ideal Rotational Motion Sensor: relative angular velocity and angle as signals.",
    name: IdealRotationalMotionSensor,
    domain: Rotational,
    across: w,
    through: t,
    effort_unit: "N*m",
    speed_output: W,
    position_output: A,
    speed_unit: "rad/s",
    position_unit: "rad"
);
