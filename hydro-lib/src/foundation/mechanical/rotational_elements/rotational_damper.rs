//! Rotational Damper (Foundation/Mechanical/Rotational Elements).
//!
//! ```text
//! T = D·ω,   ω = ω_R − ω_C
//! ```
//! Positive direction R → C.

use crate::foundation::domains::Rotational;
use crate::foundation::mechanical::templates::{RotationalFlanges, damper};

damper!(
    doc: "Rotational Damper: ideal viscous rotational damper.",
    name: RotationalDamper,
    flanges: RotationalFlanges,
    across: w,
    through: t,
    effort_unit: "N*m",
    damping: 0.001,
    damping_unit: "N*m/(rad/s)"
);
