//! Shuttle Valve (SimHydraulics/Valves/Directional Valves).
//!
//! ```text
//! p_c = p_A − p_A1
//! A_AB  = ramp(p_c; p_cr, p_cr + p_op; A_leak → A_max)
//! A_A1B = ramp(p_c; p_cr, p_cr + p_op; A_max → A_leak)
//! q_AB = orifice law on p_A − p_B,   q_A1B = orifice law on p_A1 − p_B   (errata §0)
//! ```
//! Interpretation (errata): both areas are functions of the control
//! differential p_c (the manual prints them against each path's own
//! pressure); no flow between A and A1; p_cr ≤ 0 is checked. The areas'
//! thresholds are continuous switches (`ramp`); the regimes are located
//! as events (`orifice_flow_located`, a pressure-operated valve).

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

use crate::foundation::hydraulic::laws::{orifice_flow_located, ramp};

component! {
    /// Shuttle Valve: connects B to whichever of A and A1 has the higher pressure.
    pub ShuttleValve {
        nodes {
            /// First inlet.
            A: Hydraulic,
            /// Second inlet.
            A1: Hydraulic,
            /// Outlet.
            B: Hydraulic,
        }
        parameters {
            /// Maximum passage area.
            area_max: 1e-4 "m^2",
            /// Cracking pressure p_cr.
            p_crack: -1e4 "Pa",
            /// Opening pressure p_op.
            p_open: 1e4 "Pa",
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
            p_crack <= 0.0;
            p_open > 0.0;
            cd > 0.0;
            re_cr > 0.0;
        }
        variables {
            /// Flow rate from A to B.
            q_ab: 0.0 "m^3/s",
            /// Flow rate from A1 to B.
            q_a1b: 0.0 "m^3/s",
        }
        branches {
            q_ab: A.q -> B.q;
            q_a1b: A1.q -> B.q;
        }
        intermediates {
            p_c = A.p - A1.p;
        }
        equations {
            q_ab == orifice_flow_located(ramp(p_c, p_crack, p_crack + p_open, area_leak, area_max), A.p - B.p, cd, re_cr);
            q_a1b == orifice_flow_located(ramp(p_c, p_crack, p_crack + p_open, area_max, area_leak), A1.p - B.p, cd, re_cr);
        }
    }
}
