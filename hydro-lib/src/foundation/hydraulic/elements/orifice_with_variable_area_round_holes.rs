//! Orifice with Variable Area Round Holes (Foundation/Hydraulic/Hydraulic Elements).
//!
//! ```text
//! h = x₀ + x·or
//! A(h) = A_leak                                        for h ≤ 0
//!      = z·d₀²/8·(θ − sin θ) + A_leak,  θ = 2·acos(1 − 2h/d₀)   for 0 < h < d₀
//!      = z·π·d₀²/4 + A_leak                            for h ≥ d₀
//! q = orifice law (laminar/turbulent on p_cr, errata §0),  D_H = √(4A/π)
//! ```
//! z holes of diameter d₀ uncovered by a sliding spool. Interpretation
//! (errata): the fully open area is z·π·d₀²/4 (the manual prints one hole's
//! area, which would jump at h = d₀); the partly open branch keeps the
//! manual's + A_leak, so A(h) is continuous. Both ends of the opening are
//! therefore `no_event` conditions (no zero crossing), as is the orifice
//! law's regime. Defaults as the manual (Re_cr 10).

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

use crate::foundation::hydraulic::laws::orifice_flow;

use super::partials::{FlowPath, VariableOrificeCoefficients};

component! {
    /// Orifice with Variable Area Round Holes: orifice of round holes in a sleeve.
    pub OrificeWithVariableAreaRoundHoles extends FlowPath, VariableOrificeCoefficients(cd: 0.6, re_cr: 10.0, area_leak: 1e-15 "m^2") {
        inputs {
            /// Spool displacement x.
            S: "m",
        }
        parameters {
            /// Diameter of round holes d₀.
            d0: 5e-3 "m",
            /// Number of round holes z.
            holes: int 6,
            /// Initial opening x₀.
            x0: 0.0 "m",
            /// Orifice orientation.
            orientation: "Opens in positive direction" in ["Opens in positive direction", "Opens in negative direction"],
        }
        checks {
            d0 > 0.0;
            holes >= 1;
        }
        intermediates {
            or = if orientation == "Opens in positive direction" { 1.0 } else { -1.0 };
            h = x0 + S * or;
            theta = 2.0 * acos(1.0 - 2.0 * h / d0);
            area = if no_event(h <= 0.0) {
                area_leak
            } else if no_event(h < d0) {
                holes * d0^2 / 8.0 * (theta - sin(theta)) + area_leak
            } else {
                holes * PI * d0^2 / 4.0 + area_leak
            };
        }
        equations {
            q == orifice_flow(area, A.p - B.p, cd, re_cr);
        }
    }
}
