//! Ball Valve (SimHydraulics/Valves/Flow Control Valves).
//!
//! ```text
//! h = x₀ + x
//! A = A_leak                                   h ≤ 0
//!   = π·r_O·(1 − r_B²/D²)·D + A_leak           0 < h < h_max,   D = √((√(r_B² − r_O²) + h)² + r_O²)
//!   = A_max + A_leak                           h ≥ h_max,       A_max = π·d_O²/4
//! q = orifice law (errata §0)
//! ```
//! Interpretations (errata): r_B² in the area and h (not h²) in D, + A_leak
//! in the middle branch, so A is continuous; h_max, undefined in the manual,
//! is the opening at which the middle branch reaches A_max, here in closed
//! form: D* = (r_O + √(r_O² + 4r_B²))/2, h_max = √(D*² − r_O²) − √(r_B² − r_O²)
//! (1.566 mm for the defaults, as the errata give). D_H = √(4A/π) as printed.

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

use crate::foundation::hydraulic::laws::orifice_flow;

use crate::foundation::hydraulic::elements::partials::{FlowPath, VariableOrificeCoefficients};

component! {
    /// Ball Valve: orifice closed by a ball on a round seat.
    pub BallValve extends FlowPath, VariableOrificeCoefficients(cd: 0.65, re_cr: 10.0) {
        inputs {
            /// Ball displacement x.
            S: "m",
        }
        parameters {
            /// Valve ball diameter d_B.
            d_ball: 0.01 "m",
            /// Orifice diameter d_O.
            d_orifice: 0.005 "m",
            /// Initial opening x₀.
            x0: 0.0 "m",
        }
        checks {
            d_orifice > 0.0;
            d_ball > d_orifice;
            x0 >= 0.0;
        }
        intermediates {
            h = x0 + S;
            r_b = d_ball / 2.0;
            r_o = d_orifice / 2.0;
            seat = sqrt(r_b^2 - r_o^2);
            d_edge = sqrt((seat + h)^2 + r_o^2);
            area_max = PI * d_orifice^2 / 4.0;
            d_full = (r_o + sqrt(r_o^2 + 4.0 * r_b^2)) / 2.0;
            h_max = sqrt(d_full^2 - r_o^2) - seat;
            area = if no_event(h <= 0.0) {
                area_leak
            } else if no_event(h < h_max) {
                PI * r_o * (1.0 - r_b^2 / d_edge^2) * d_edge + area_leak
            } else {
                area_max + area_leak
            };
        }
        equations {
            q == orifice_flow(area, A.p - B.p, cd, re_cr);
        }
    }
}
