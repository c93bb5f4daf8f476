//! Needle Valve (SimHydraulics/Valves/Flow Control Valves).
//!
//! ```text
//! h = x₀ + x,   β = α/2 (α the full cone angle)
//! A = A_leak                                   h ≤ 0
//!   = π·h·sin β·(d_s − h·sin β·cos β) + A_leak 0 < h < h_max
//!   = A_max + A_leak                           h ≥ h_max,   A_max = π·d_s²/4
//! h_max = (a₁ − √(a₁² − 4a₂·A_max))/(2a₂),   a₁ = π·d_s·sin β,   a₂ = π·sin²β·cos β
//! q = orifice law (errata §0)
//! ```
//! Interpretations (errata): the π lost from the printed area; h_max (not
//! defined in the manual) is where the frustum area reaches A_max (2.294 mm
//! for the defaults). D_H = √(4A/π) as printed.

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

use crate::foundation::hydraulic::laws::orifice_flow;

use crate::foundation::hydraulic::elements::partials::{FlowPath, VariableOrificeCoefficients};

component! {
    /// Needle Valve: orifice closed by a conical needle.
    pub NeedleValve extends FlowPath, VariableOrificeCoefficients(cd: 0.65, re_cr: 10.0) {
        inputs {
            /// Needle displacement x.
            S: "m",
        }
        parameters {
            /// Variable orifice diameter d_s.
            d_orifice: 0.005 "m",
            /// Valve cone angle α.
            cone_angle: 90.0 "deg",
            /// Initial opening x₀.
            x0: 0.0 "m",
        }
        checks {
            d_orifice > 0.0;
            cone_angle > 0.0 && cone_angle < PI;
            x0 >= 0.0;
        }
        intermediates {
            h = x0 + S;
            beta = cone_angle / 2.0;
            area_max = PI * d_orifice^2 / 4.0;
            a1 = PI * d_orifice * sin(beta);
            a2 = PI * sin(beta)^2 * cos(beta);
            h_max = (a1 - sqrt(a1^2 - 4.0 * a2 * area_max)) / (2.0 * a2);
            area = if no_event(h <= 0.0) {
                area_leak
            } else if no_event(h < h_max) {
                PI * h * sin(beta) * (d_orifice - h * sin(beta) * cos(beta)) + area_leak
            } else {
                area_max + area_leak
            };
        }
        equations {
            q == orifice_flow(area, A.p - B.p, cd, re_cr);
        }
    }
}
