//! Orifice with Variable Area Slot (Foundation/Hydraulic/Hydraulic Elements).
//!
//! ```text
//! h = x₀ + x·or,   A(h) = b·h + A_leak  for h > 0,   A_leak  for h ≤ 0
//! q = orifice law (laminar/turbulent on p_cr, errata §0),  D_H = √(4A/π)
//! ```
//! A rectangular slot of width b uncovered by a spool. Interpretations
//! (errata): sign(p) stands outside the square root; the area has no upper
//! limit; the leakage is additive, as the manual prints. The opening's edge
//! is continuous, a `no_event` condition, as is the orifice law's regime.

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

use crate::foundation::hydraulic::laws::orifice_flow;

use super::partials::{FlowPath, VariableOrificeCoefficients};

component! {
    /// Orifice with Variable Area Slot: rectangular slot opened by a spool.
    pub OrificeWithVariableAreaSlot extends FlowPath, VariableOrificeCoefficients {
        inputs {
            /// Spool displacement x.
            S: "m",
        }
        parameters {
            /// Orifice width b.
            width: 1e-2 "m",
            /// Initial opening x₀.
            x0: 0.0 "m",
            /// Orifice orientation.
            orientation: "Opens in positive direction" in ["Opens in positive direction", "Opens in negative direction"],
        }
        checks {
            width > 0.0;
        }
        intermediates {
            or = if orientation == "Opens in positive direction" { 1.0 } else { -1.0 };
            h = x0 + S * or;
            area = if no_event(h > 0.0) { width * h + area_leak } else { area_leak };
        }
        equations {
            q == orifice_flow(area, A.p - B.p, cd, re_cr);
        }
    }
}
