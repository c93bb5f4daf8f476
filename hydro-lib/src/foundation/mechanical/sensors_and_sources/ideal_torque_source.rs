//! Ideal Torque Source (Foundation/Mechanical/Mechanical Sensors and Sources).
//!
//! ```text
//! T = S   (acting from C to R),   ω = ω_R − ω_C
//! ```
//! Positive direction C → R.

use crate::foundation::domains::Rotational;
use crate::foundation::mechanical::templates::{RotationalFlanges, effort_source};

effort_source!(
    doc: "Ideal Torque Source: torque set by the signal S.",
    name: IdealTorqueSource,
    flanges: RotationalFlanges,
    through: t,
    effort_unit: "N*m"
);
