//! Variable-Displacement Motor (SimHydraulics/Pumps and Motors).
//!
//! ```text
//! D = D_max/x_max·sat(x, −x_max, x_max)   or   D = D_tab(x)
//! q = D·ω + k_leak·p,   T = D·p·η_mech (delivered at S),   p = p_A − p_B,   k_HP sized with D_max
//! ```
//! As the Variable-Displacement Pump (errata), with the motor's leakage sign
//! and torque; the table keeps the manual's name "Pump displacements table".

use super::machine::variable_machine;
use crate::foundation::domains::{Hydraulic, Rotational};

variable_machine! {
    doc "Variable-Displacement Motor: motor whose displacement is set by the control member C.",
    name VariableDisplacementMotor, inlet A, outlet B, leak +, torque (-displacement * p * eta_mech), pressure (A.p - B.p)
}
