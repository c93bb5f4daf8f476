//! Pressure Compensator (Foundation/Hydraulic/Hydraulic Elements).
//!
//! ```text
//! A(p_XY) = ramp(p_XY; p_set, p_set + p_reg; A_max → A_leak),   p_XY = p_X − p_Y
//! q = orifice law on p = p_A − p_B (errata §0)
//! ```
//! Interpretations (errata): the area closes against the control
//! differential p_XY (the manual's middle branch prints p_A − p_B); the
//! slope is (A_max − A_leak)/p_reg; the printed "h = x₀ + x·or" does not
//! belong here; X and Y draw no flow. Thresholds and regime are events.
//! A building block of the Pressure Reducing and the
//! Pressure-Compensated Flow Control Valves.)

use hydro_macros::component;

use crate::foundation::hydraulic::laws::{orifice_flow, ramp};

component! {
    /// Pressure Compensator: a normally open orifice closed by a control pressure differential.
    pub PressureCompensator {
        nodes {
            /// Inlet.
            A: hydraulic,
            /// Outlet.
            B: hydraulic,
            /// Control port X.
            X: hydraulic,
            /// Control port Y.
            Y: hydraulic,
        }
        parameters {
            /// Maximum passage area.
            area_max: 1e-4 "m^2",
            /// Valve pressure setting.
            p_set: 3e6 "Pa",
            /// Valve regulation range.
            p_reg: 1.5e5 "Pa",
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
        equations {
            q == orifice_flow(ramp(X.p - Y.p, p_set, p_set + p_reg, area_max, area_leak), A.p - B.p, cd, re_cr);
        }
    }
}
