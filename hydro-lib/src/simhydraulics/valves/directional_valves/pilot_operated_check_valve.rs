//! Pilot-Operated Check Valve (SimHydraulics/Valves/Directional Valves).
//!
//! ```text
//! p_e = p_A − p_B + k_p·p_X                (k_p = A_X/A_A, the pilot area ratio)
//! A(p_e) = the Check Valve's area law on p_e
//! q = orifice law on p = p_A − p_B (errata §0)
//! ```
//! The pilot port X draws no flow (errata). The thresholds are the `ramp`'s
//! (no zero crossing); the regime is located as an event
//! (`orifice_flow_located`, a pressure-operated valve).

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

use crate::foundation::hydraulic::elements::partials::{
    FlowPath, MaximumPassage, VariableOrificeCoefficients,
};

use crate::foundation::hydraulic::laws::{orifice_flow_located, ramp};

component! {
    /// Pilot-Operated Check Valve: a check valve that a pilot pressure opens for reverse flow.
    pub PilotOperatedCheckValve extends FlowPath, MaximumPassage, VariableOrificeCoefficients {
        nodes {
            /// Pilot port.
            X: Hydraulic,
        }
        parameters {
            /// Cracking pressure.
            p_crack: 3e4 "Pa",
            /// Maximum opening pressure.
            p_max: 1.2e5 "Pa",
            /// Pilot ratio k_p (area ratio A_X/A_A).
            pilot_ratio: 5.0,
        }
        checks {
            p_max > p_crack;
            pilot_ratio > 0.0;
        }
        intermediates {
            p = A.p - B.p;
            p_e = p + pilot_ratio * X.p;
        }
        equations {
            q == orifice_flow_located(ramp(p_e, p_crack, p_max, area_leak, area_max), p, cd, re_cr);
        }
    }
}
