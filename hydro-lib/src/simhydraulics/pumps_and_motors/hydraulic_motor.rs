//! Hydraulic Motor (SimHydraulics/Pumps and Motors).
//!
//! ```text
//! q = D·ω + k_leak·p,   T = D·p·η_mech (delivered at S),   p = p_A − p_B
//! k_leak = k_HP/ν,   k_HP = D·ω_nom·(1 − η_V)·ν_nom/p_nom,   η_mech = η_total/η_V
//! ```
//! Flow from A to B through the motor; the efficiency applies identically
//! in all quadrants (errata). The law is the shared displacement machine.

use super::machine::fixed_machine;
use crate::foundation::domains::{Hydraulic, Rotational};

fixed_machine! {
    doc "Hydraulic Motor: positive-displacement motor of constant displacement.",
    name HydraulicMotor, inlet A, outlet B, leak +, torque (-displacement * p * eta_mech),
    pressure (A.p - B.p), displacement "Motor displacement."
}
