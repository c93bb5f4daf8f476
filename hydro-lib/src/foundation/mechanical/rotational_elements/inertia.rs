//! Inertia (Foundation/Mechanical/Rotational Elements).
//!
//! ```text
//! T = J·dω/dt     (ω absolute angular velocity of the port)
//! ```
//! One port, `I` (the errata name it I). Positive direction from the port to
//! the reference. Default 0.001 kg·m² as the manual prints it (the errata note
//! 0.01 in a later release). The hidden initial velocity (default 0) is honoured.

use crate::foundation::domains::Rotational;
use crate::foundation::mechanical::templates::inertia;

inertia!(
    doc: "Inertia: ideal rotational inertia.",
    name: Inertia,
    port: I,
    domain: Rotational,
    across: w,
    through: t,
    effort_unit: "N*m",
    speed_unit: "rad/s",
    parameter: inertia,
    value: 0.001,
    value_unit: "kg*m^2"
);
