//! Ideal Force Source (Foundation/Mechanical/Mechanical Sensors and Sources).
//!
//! ```text
//! F = S   (acting from C to R),   v = v_R − v_C
//! ```
//! Positive direction C → R: a positive signal is a force acting from C to R.

use crate::foundation::mechanical::templates::effort_source;

effort_source!(
    "Ideal Force Source: force set by the signal S.",
    IdealForceSource,
    translational,
    f,
    "N"
);
