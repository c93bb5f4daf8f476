//! Ideal Torque Sensor (Foundation/Mechanical/Mechanical Sensors and Sources).
//!
//! ```text
//! T = torque through the sensor from R to C,   ω_R = ω_C
//! ```
//! Positive direction R → C.

use crate::foundation::domains::Rotational;
use crate::foundation::mechanical::templates::effort_sensor;

effort_sensor!(
    doc: "Ideal Torque Sensor: torque through it as a signal.",
    name: IdealTorqueSensor,
    domain: Rotational,
    across: w,
    through: t,
    effort_unit: "N*m",
    output: T
);
