//! Translational Damper (Foundation/Mechanical/Translational Elements).
//!
//! ```text
//! F = D·v,   v = v_R − v_C
//! ```
//! Positive direction R → C.

use crate::foundation::mechanical::templates::damper;

damper!(
    "Translational Damper: ideal viscous damper.",
    TranslationalDamper,
    translational,
    v,
    f,
    "N",
    100.0,
    "N/(m/s)"
);
