//! Translational Spring (Foundation/Mechanical/Translational Elements).
//!
//! ```text
//! F = K·x,   dx/dt = v_R − v_C,   x(0) = x_init
//! ```
//! Positive direction R → C: the force is positive when it acts from R to C
//! (transmitted through the spring). The deformation x is the state.

use crate::foundation::domains::Translational;
use crate::foundation::mechanical::templates::{TranslationalFlanges, spring};

spring!(
    doc: "Translational Spring: ideal linear spring.",
    name: TranslationalSpring,
    flanges: TranslationalFlanges,
    across: v,
    through: f,
    effort_unit: "N",
    position_unit: "m",
    stiffness: 1000.0,
    stiffness_unit: "N/m"
);
