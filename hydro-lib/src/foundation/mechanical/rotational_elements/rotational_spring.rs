//! Rotational Spring (Foundation/Mechanical/Rotational Elements).
//!
//! ```text
//! T = K·φ,   dφ/dt = ω_R − ω_C,   φ(0) = φ_init
//! ```
//! Positive direction R → C: the torque is positive when it acts from R to C.

use crate::foundation::mechanical::templates::spring;

spring!(
    "Rotational Spring: ideal torsional spring.",
    RotationalSpring,
    rotational,
    w,
    t,
    "N*m",
    "rad",
    10.0,
    "N*m/rad"
);
