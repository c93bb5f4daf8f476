//! Translational Damper (Foundation/Mechanical/Translational Elements).
//!
//! ```text
//! F = D·v,   v = v_R − v_C
//! ```
//! Positive direction R → C.

use crate::foundation::domains::Translational;
use crate::foundation::mechanical::templates::{TranslationalFlanges, damper};

damper!(
    doc: "Translational Damper: ideal viscous damper.",
    name: TranslationalDamper,
    flanges: TranslationalFlanges,
    across: v,
    through: f,
    effort_unit: "N",
    damping: 100.0,
    damping_unit: "N/(m/s)"
);
