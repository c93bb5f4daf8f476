//! Fixed-Displacement Pump (SimHydraulics/Pumps and Motors).
//!
//! ```text
//! q = D·ω − k_leak·p,   T = D·p/η_mech,   p = p_P − p_T
//! k_leak = k_HP/ν,   k_HP = D·ω_nom·(1 − η_V)·ν_nom/p_nom,   η_mech = η_total/η_V
//! ```
//! Flow from the suction T to the outlet P; T is the torque drawn at the
//! shaft S. The law is the shared displacement machine (`machine`).

use super::machine::fixed_machine;
use crate::foundation::domains::{Hydraulic, Rotational};

fixed_machine! {
    doc "Fixed-Displacement Pump: positive-displacement pump of constant displacement.",
    name FixedDisplacementPump, inlet T, outlet P, leak -, torque (displacement * p / eta_mech),
    pressure (P.p - T.p), displacement "Pump displacement."
}
