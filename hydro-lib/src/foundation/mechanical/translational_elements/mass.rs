//! Mass (Foundation/Mechanical/Translational Elements).
//!
//! ```text
//! F = m·dv/dt     (v absolute velocity of the port)
//! ```
//! One port, `M` (unlabeled in the manual; the errata name it M). Positive
//! direction from the port to the reference: the inertia force is positive
//! when the mass accelerates in the positive direction. The hidden initial
//! velocity (default 0) is the port velocity's high-priority start value.

use crate::foundation::domains::Translational;
use crate::foundation::mechanical::templates::inertia;

inertia!(
    doc: "Mass: ideal translational mass.",
    name: Mass,
    port: M,
    domain: Translational,
    across: v,
    through: f,
    effort_unit: "N",
    speed_unit: "m/s",
    parameter: mass,
    value: 1.0,
    value_unit: "kg"
);
