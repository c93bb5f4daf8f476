//! Ideal Angular Velocity Source (Foundation/Mechanical/Mechanical Sensors and Sources).
//!
//! ```text
//! ω_R − ω_C = S
//! ```
//! Positive direction R → C; the torque through the source adapts.

use crate::foundation::domains::Rotational;
use crate::foundation::mechanical::templates::{RotationalFlanges, velocity_source};

velocity_source!(
    doc: "Ideal Angular Velocity Source: relative angular velocity set by the signal S.",
    name: IdealAngularVelocitySource,
    flanges: RotationalFlanges,
    across: w,
    through: t,
    effort_unit: "N*m",
    speed_unit: "rad/s"
);
