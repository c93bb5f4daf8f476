//! Check Valve (SimHydraulics/Valves/Directional Valves).
//!
//! ```text
//! A(p) = A_leak                                      p ≤ p_crack
//!      = A_leak + (A_max − A_leak)·(p − p_crack)/(p_max − p_crack)
//!      = A_max                                       p ≥ p_max
//! q = orifice law (errata §0),   p = p_A − p_B
//! ```
//! Flow A → B when the pressure differential exceeds the cracking
//! pressure; the area is continuous (errata). The area law is the DSL's
//! `ramp`, whose thresholds are continuous and no zero crossings; the
//! regime is located as an event (`orifice_flow_located`, a
//! pressure-operated valve).

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

use crate::foundation::hydraulic::elements::partials::{
    FlowPath, MaximumPassage, VariableOrificeCoefficients,
};

use crate::foundation::hydraulic::laws::{orifice_flow_located, ramp};

component! {
    /// Check Valve: flow in one direction, blocked in the other.
    pub CheckValve extends FlowPath, MaximumPassage, VariableOrificeCoefficients {
        parameters {
            /// Cracking pressure.
            p_crack: 3e4 "Pa",
            /// Maximum opening pressure.
            p_max: 1.2e5 "Pa",
        }
        checks {
            p_max > p_crack;
        }
        intermediates {
            p = A.p - B.p;
        }
        equations {
            q == orifice_flow_located(ramp(p, p_crack, p_max, area_leak, area_max), p, cd, re_cr);
        }
    }
}
