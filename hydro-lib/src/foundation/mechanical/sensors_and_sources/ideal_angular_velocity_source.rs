//! Ideal Angular Velocity Source (Foundation/Mechanical/Mechanical Sensors and Sources).
//!
//! ```text
//! ω_R − ω_C = S
//! ```
//! Positive direction R → C; the torque through the source adapts.

use crate::foundation::mechanical::templates::velocity_source;

velocity_source!(
    "Ideal Angular Velocity Source: relative angular velocity set by the signal S.",
    IdealAngularVelocitySource,
    rotational,
    w,
    t,
    "N*m",
    "rad/s"
);
