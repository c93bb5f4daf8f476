//! Ideal Translational Velocity Source (Foundation/Mechanical/Mechanical Sensors and Sources).
//!
//! ```text
//! v_R − v_C = S
//! ```
//! Positive direction R → C; the force through the source adapts.

use crate::foundation::domains::Translational;
use crate::foundation::mechanical::templates::{TranslationalFlanges, velocity_source};

velocity_source!(
    doc: "Ideal Translational Velocity Source: relative velocity set by the signal S.",
    name: IdealTranslationalVelocitySource,
    flanges: TranslationalFlanges,
    across: v,
    through: f,
    effort_unit: "N",
    speed_unit: "m/s"
);
