//! Mass (Foundation/Mechanical/Translational Elements).
//!
//! ```text
//! F = m·dv/dt     (v absolute velocity of the port)
//! ```
//! One port, `M` (unlabeled in the manual; the errata name it M). Positive
//! direction from the port to the reference: the inertia force is positive
//! when the mass accelerates in the positive direction. The hidden initial
//! velocity (default 0) is the port velocity's high-priority start value.

use crate::foundation::mechanical::templates::inertia;

inertia!(
    "Mass: ideal translational mass.",
    Mass,
    M,
    translational,
    v,
    f,
    "N",
    "m/s",
    mass,
    1.0,
    "kg"
);
