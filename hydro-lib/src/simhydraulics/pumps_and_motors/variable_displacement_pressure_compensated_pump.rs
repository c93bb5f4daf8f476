//! Variable-Displacement Pressure-Compensated Pump (SimHydraulics/Pumps and Motors).
//!
//! ```text
//! D = D_max                               for p ≤ p_set
//! D = D_max/p_reg·(p_set + p_reg − p)     for p_set < p < p_max = p_set + p_reg
//! D = 0                                   for p ≥ p_max
//! q = D·ω − k_leak·p,   T = D·p/η_mech,   p = p_P − p_T,   k_HP sized with D_max
//! ```
//! The leakage persists at D = 0 (errata). D is continuous across both
//! pressure thresholds, so they are `no_event` conditions (no zero
//! crossing).

use super::machine::machine;
use crate::foundation::domains::{Hydraulic, Rotational};

machine! {
    doc "Variable-Displacement Pressure-Compensated Pump: displacement reduced as the outlet pressure rises.",
    name VariableDisplacementPressureCompensatedPump, inlet T, outlet P, leak -, torque (displacement * p / eta_mech),
    eta_v 0.85, eta_total 0.75,
    inputs {}
    parameters {
        /// Maximum displacement.
        d_max: 5e-6 "m^3/rad",
        /// Setting pressure.
        p_set: 1e7 "Pa",
        /// Pressure regulation range.
        p_reg: 6e5 "Pa",
    }
    checks {
        d_max > 0.0;
        p_reg > 0.0;
    }
    intermediates {
        p = P.p - T.p;
        displacement = if no_event(p <= p_set) {
            d_max
        } else if no_event(p < p_set + p_reg) {
            d_max / p_reg * (p_set + p_reg - p)
        } else {
            0.0
        };
        d_nom = d_max;
    }
}
