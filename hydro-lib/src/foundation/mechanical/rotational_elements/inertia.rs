//! Inertia (Foundation/Mechanical/Rotational Elements).
//!
//! ```text
//! T = J·dω/dt     (ω absolute angular velocity of the port)
//! ```
//! One port, `I` (the errata name it I). Positive direction from the port to
//! the reference. Default 0.001 kg·m² as the manual prints it (the errata note
//! 0.01 in a later release). The hidden initial velocity (default 0) is honoured.

use crate::foundation::mechanical::templates::inertia;

inertia!(
    "Inertia: ideal rotational inertia.",
    Inertia,
    I,
    rotational,
    w,
    t,
    "N*m",
    "rad/s",
    inertia,
    0.001,
    "kg*m^2"
);
