//! Rotational Spring (Foundation/Mechanical/Rotational Elements).
//!
//! ```text
//! T = K·φ,   dφ/dt = ω_R − ω_C,   φ(0) = φ_init
//! ```
//! Positive direction R → C: the torque is positive when it acts from R to C.

use crate::foundation::domains::Rotational;
use crate::foundation::mechanical::templates::{RotationalFlanges, spring};

spring!(
    doc: "Rotational Spring: ideal torsional spring.",
    name: RotationalSpring,
    flanges: RotationalFlanges,
    across: w,
    through: t,
    effort_unit: "N*m",
    position_unit: "rad",
    stiffness: 10.0,
    stiffness_unit: "N*m/rad"
);
