//! Pressure Relief Valve (SimHydraulics/Valves/Pressure Control Valves).
//!
//! ```text
//! A(p) = ramp(p; p_set, p_set + p_reg; A_leak → A_max),   p = p_A − p_B
//! q = orifice law (errata §0)
//! ```
//! Interpretation (errata): the slope is (A_max − A_leak)/p_reg, so the area
//! is continuous at p_max (the manual prints A_max/p_reg). The default
//! setting "50e5" is 5 MPa. The thresholds are the `ramp`'s, continuous
//! and with no zero crossing; the regime is an event.

use hydro_macros::component;

use crate::foundation::hydraulic::laws::{orifice_flow, ramp};

component! {
    /// Pressure Relief Valve: opens to limit the pressure differential.
    pub PressureReliefValve {
        nodes {
            /// Valve inlet.
            A: hydraulic,
            /// Valve outlet.
            B: hydraulic,
        }
        parameters {
            /// Maximum passage area.
            area_max: 1e-4 "m^2",
            /// Valve pressure setting.
            p_set: 50e5 "Pa",
            /// Valve regulation range.
            p_reg: 5e5 "Pa",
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
            p_reg > 0.0;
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
            q == orifice_flow(ramp(p, p_set, p_set + p_reg, area_leak, area_max), p, cd, re_cr);
        }
    }
}
