//! Pressure Compensator (Foundation/Hydraulic/Hydraulic Elements).
//!
//! ```text
//! A(p_XY) = ramp(p_XY; p_set, p_set + p_reg; A_max → A_leak),   p_XY = p_X − p_Y
//! q = orifice law on p = p_A − p_B (errata §0)
//! ```
//! Interpretations (errata): the area closes against the control
//! differential p_XY (the manual's middle branch prints p_A − p_B); the
//! slope is (A_max − A_leak)/p_reg; the printed "h = x₀ + x·or" does not
//! belong here; X and Y draw no flow. The area's thresholds are
//! continuous switches (`ramp`); the regime is located as an event
//! (`orifice_flow_located`, a pressure-operated valve).
//! A building block of the Pressure Reducing and the
//! Pressure-Compensated Flow Control Valves.)

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

use super::partials::{FlowPath, MaximumPassage, PressureSetting, VariableOrificeCoefficients};

use crate::foundation::hydraulic::laws::{orifice_flow_located, ramp};

component! {
    /// Pressure Compensator: a normally open orifice closed by a control pressure differential.
    pub PressureCompensator extends
        FlowPath,
        MaximumPassage,
        PressureSetting(p_set: 3e6 "Pa", p_reg: 1.5e5 "Pa"),
        VariableOrificeCoefficients
    {
        nodes {
            /// Control port X.
            X: Hydraulic,
            /// Control port Y.
            Y: Hydraulic,
        }
        equations {
            q == orifice_flow_located(ramp(X.p - Y.p, p_set, p_set + p_reg, area_max, area_leak), A.p - B.p, cd, re_cr);
        }
    }
}
