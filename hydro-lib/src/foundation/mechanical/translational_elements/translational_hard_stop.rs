//! Translational Hard Stop (Foundation/Mechanical/Translational Elements).
//!
//! ```text
//! F = K_p·(δ − g_p) + D_p·(v_R − v_C)   for δ > g_p
//! F = 0                                 for g_n ≤ δ ≤ g_p
//! F = K_n·(δ − g_n) + D_n·(v_R − v_C)   for δ < g_n
//! dδ/dt = v_R − v_C,  δ(0) = 0
//! ```
//! Interpretation (errata): the manual prints the contact force as K·δ,
//! which jumps by K·g at contact; the continuous penetration form K·(δ − g)
//! is used. δ is a state measured from the initial position. The damping
//! acts over the whole contact, also while separating (the force can become
//! tensile, as the manual warns). Both bounds are zero-crossing events.
//! Defaults as the manual prints them (±0.005 m, 10e6 N/m, 150 N·s/m).
//! Positive direction R → C.

use crate::foundation::domains::Translational;
use crate::foundation::mechanical::templates::{TranslationalFlanges, hard_stop};

hard_stop!(
    doc: "Translational Hard Stop: double-sided stop with stiffness and damping.",
    name: TranslationalHardStop,
    flanges: TranslationalFlanges,
    across: v,
    through: f,
    effort_unit: "N",
    position_unit: "m",
    bound: 0.005,
    stiffness: 10e6,
    stiffness_unit: "N/m",
    damping: 150.0,
    damping_unit: "N*s/m"
);
