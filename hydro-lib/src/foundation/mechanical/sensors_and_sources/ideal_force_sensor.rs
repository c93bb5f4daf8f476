//! Ideal Force Sensor (Foundation/Mechanical/Mechanical Sensors and Sources).
//!
//! ```text
//! F = force through the sensor from R to C,   v_R = v_C
//! ```
//! A positive force applied at R (the positive probe) gives a positive signal.

use crate::foundation::domains::Translational;
use crate::foundation::mechanical::templates::effort_sensor;

effort_sensor!(
    doc: "Ideal Force Sensor: force through it as a signal.",
    name: IdealForceSensor,
    domain: Translational,
    across: v,
    through: f,
    effort_unit: "N",
    output: F
);
