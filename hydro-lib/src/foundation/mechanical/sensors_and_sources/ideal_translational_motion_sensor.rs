//! Ideal Translational Motion Sensor (Foundation/Mechanical/Mechanical Sensors and Sources).
//!
//! ```text
//! V = v_R − v_C,   dP/dt = v_R − v_C,   P(0) = initial position;  no force drawn
//! ```
//! Positive direction R → C.

use crate::foundation::domains::Translational;
use crate::foundation::mechanical::templates::motion_sensor;

motion_sensor!(
    doc: "Ideal Translational Motion Sensor: relative velocity and position as signals.",
    name: IdealTranslationalMotionSensor,
    domain: Translational,
    across: v,
    through: f,
    effort_unit: "N",
    speed_output: V,
    position_output: P,
    speed_unit: "m/s",
    position_unit: "m"
);
