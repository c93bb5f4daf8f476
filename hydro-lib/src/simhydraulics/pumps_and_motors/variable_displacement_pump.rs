//! Variable-Displacement Pump (SimHydraulics/Pumps and Motors).
//!
//! ```text
//! D = D_max/x_max·sat(x, −x_max, x_max)     "By maximum displacement and control member stroke"
//! D = D_tab(x)                              "By displacement vs. control member position table"
//! q = D·ω − k_leak·p,   T = D·p/η_mech,   p = p_P − p_T,   k_HP sized with D_max
//! ```
//! x is the control member position at C. Interpretations (errata): the
//! leakage is sized with D_max, also in the table parameterisation, where
//! D_max is the largest |D_tab| (proposed, unverified: our choice); the
//! displacement is reversible. Saturation at ±x_max is a zero-crossing event.

use super::machine::variable_machine;
use crate::foundation::domains::{Hydraulic, Rotational};

variable_machine! {
    doc "Variable-Displacement Pump: pump whose displacement is set by the control member C.",
    name VariableDisplacementPump, inlet T, outlet P, leak -, torque (displacement * p / eta_mech), pressure (P.p - T.p)
}
