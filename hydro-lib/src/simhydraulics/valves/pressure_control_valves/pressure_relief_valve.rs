//! Pressure Relief Valve (SimHydraulics/Valves/Pressure Control Valves).
//!
//! ```text
//! A(p) = ramp(p; p_set, p_set + p_reg; A_leak → A_max),   p = p_A − p_B
//! q = orifice law (errata §0)
//! ```
//! Interpretation (errata): the slope is (A_max − A_leak)/p_reg, so the area
//! is continuous at p_max (the manual prints A_max/p_reg). The default
//! setting "50e5" is 5 MPa. The thresholds are the `ramp`'s, continuous
//! and with no zero crossing; the regime is located as an event
//! (`orifice_flow_located`, a pressure-operated valve).

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

use crate::foundation::hydraulic::elements::partials::{
    FlowPath, MaximumPassage, PressureSetting, VariableOrificeCoefficients,
};

use crate::foundation::hydraulic::laws::{orifice_flow_located, ramp};

component! {
    /// Pressure Relief Valve: opens to limit the pressure differential.
    pub PressureReliefValve extends
        FlowPath,
        MaximumPassage,
        PressureSetting,
        VariableOrificeCoefficients
    {
        intermediates {
            p = A.p - B.p;
        }
        equations {
            q == orifice_flow_located(ramp(p, p_set, p_set + p_reg, area_leak, area_max), p, cd, re_cr);
        }
    }
}
