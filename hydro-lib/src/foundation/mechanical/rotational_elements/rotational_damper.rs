//! Rotational Damper (Foundation/Mechanical/Rotational Elements).
//!
//! ```text
//! T = D·ω,   ω = ω_R − ω_C
//! ```
//! Positive direction R → C.

use crate::foundation::mechanical::templates::damper;

damper!(
    "Rotational Damper: ideal viscous rotational damper.",
    RotationalDamper,
    rotational,
    w,
    t,
    "N*m",
    0.001,
    "N*m/(rad/s)"
);
