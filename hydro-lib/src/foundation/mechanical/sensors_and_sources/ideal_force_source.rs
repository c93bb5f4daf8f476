//! Ideal Force Source (Foundation/Mechanical/Mechanical Sensors and Sources).
//!
//! ```text
//! F = S   (acting from C to R),   v = v_R − v_C
//! ```
//! Positive direction C → R: a positive signal is a force acting from C to R.

use crate::foundation::domains::Translational;
use crate::foundation::mechanical::templates::{TranslationalFlanges, effort_source};

effort_source!(
    doc: "Ideal Force Source: force set by the signal S.",
    name: IdealForceSource,
    flanges: TranslationalFlanges,
    through: f,
    effort_unit: "N"
);
