//! Rotational Hard Stop (Foundation/Mechanical/Rotational Elements).
//!
//! ```text
//! T = K_p·(φ − g_p) + D_p·(ω_R − ω_C)   for φ > g_p
//! T = 0                                 for g_n ≤ φ ≤ g_p
//! T = K_n·(φ − g_n) + D_n·(ω_R − ω_C)   for φ < g_n
//! dφ/dt = ω_R − ω_C,  φ(0) = 0
//! ```
//! The continuous penetration form, as for the translational stop (errata).
//! Defaults ±0.1 rad, 1e6 N·m/rad, 0.01 N·m·s/rad. Both bounds are events.
//! Positive direction R → C (clockwise).

use crate::foundation::domains::Rotational;
use crate::foundation::mechanical::templates::{RotationalFlanges, hard_stop};

hard_stop!(
    doc: "Rotational Hard Stop: double-sided angular stop with stiffness and damping.",
    name: RotationalHardStop,
    flanges: RotationalFlanges,
    across: w,
    through: t,
    effort_unit: "N*m",
    position_unit: "rad",
    bound: 0.1,
    stiffness: 1e6,
    stiffness_unit: "N*m/rad",
    damping: 0.01,
    damping_unit: "N*m*s/rad"
);
