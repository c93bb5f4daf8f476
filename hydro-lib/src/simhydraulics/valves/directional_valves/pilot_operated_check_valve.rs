//! Pilot-Operated Check Valve (SimHydraulics/Valves/Directional Valves).
//!
//! ```text
//! p_e = p_A − p_B + k_p·p_X                (k_p = A_X/A_A, the pilot area ratio)
//! A(p_e) = the Check Valve's area law on p_e
//! q = orifice law on p = p_A − p_B (errata §0)
//! ```
//! The pilot port X draws no flow (errata). The thresholds are the `ramp`'s
//! (no zero crossing); the regime is an event.

use hydro_macros::component;

use crate::foundation::hydraulic::laws::{orifice_flow, ramp};

component! {
    /// Pilot-Operated Check Valve: a check valve that a pilot pressure opens for reverse flow.
    pub PilotOperatedCheckValve {
        nodes {
            /// Valve inlet.
            A: hydraulic,
            /// Valve outlet.
            B: hydraulic,
            /// Pilot port.
            X: hydraulic,
        }
        parameters {
            /// Maximum passage area.
            area_max: 1e-4 "m^2",
            /// Cracking pressure.
            p_crack: 3e4 "Pa",
            /// Maximum opening pressure.
            p_max: 1.2e5 "Pa",
            /// Pilot ratio k_p (area ratio A_X/A_A).
            pilot_ratio: 5.0,
            /// Flow discharge coefficient.
            cd: 0.7,
            /// Critical Reynolds number.
            re_cr: 12.0,
            /// Leakage area.
            area_leak: 1e-12 "m^2",
        }
        checks {
            area_max > area_leak;
            area_leak > 0.0;
            p_max > p_crack;
            pilot_ratio > 0.0;
            cd > 0.0;
            re_cr > 0.0;
        }
        variables {
            /// Flow rate from A to B.
            q: 0.0 "m^3/s",
        }
        branches { q: A.q -> B.q; }
        intermediates {
            p = A.p - B.p;
            p_e = p + pilot_ratio * X.p;
        }
        equations {
            q == orifice_flow(ramp(p_e, p_crack, p_max, area_leak, area_max), p, cd, re_cr);
        }
    }
}
