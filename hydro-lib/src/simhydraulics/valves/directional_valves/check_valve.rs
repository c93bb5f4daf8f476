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
//! regime is an event.

use hydro_macros::component;

use crate::foundation::hydraulic::laws::{orifice_flow, ramp};

component! {
    /// Check Valve: flow in one direction, blocked in the other.
    pub CheckValve {
        nodes {
            /// Valve inlet.
            A: hydraulic,
            /// Valve outlet.
            B: hydraulic,
        }
        parameters {
            /// Maximum passage area.
            area_max: 1e-4 "m^2",
            /// Cracking pressure.
            p_crack: 3e4 "Pa",
            /// Maximum opening pressure.
            p_max: 1.2e5 "Pa",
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
        }
        equations {
            q == orifice_flow(ramp(p, p_crack, p_max, area_leak, area_max), p, cd, re_cr);
        }
    }
}
