//! Linear Hydraulic Resistance (Foundation/Hydraulic/Hydraulic Elements).
//!
//! ```text
//! p = R·q,   p = p_A − p_B
//! ```
//! Positive direction A → B. The manual states the law in words only
//! ("pressure loss is directly proportional to flow rate") and prints the
//! unit of R as `Pa/m^3/s`, meaning Pa/(m^3/s) = Pa·s/m^3, which is what the
//! declaration uses (read left to right, `Pa/m^3/s` would be Pa/(m^3·s)).
//! The default 10e9 is copied verbatim (1e10 Pa·s/m^3).
//! See also: Resistive Tube.

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

component! {
    /// Linear Hydraulic Resistance: pipeline with linear resistance losses.
    pub LinearHydraulicResistance {
        nodes {
            /// Resistance inlet.
            A: Hydraulic,
            /// Resistance outlet.
            B: Hydraulic,
        }
        parameters {
            /// Resistance.
            resistance: 10e9 "Pa*s/m^3",
        }
        checks { resistance > 0.0; }
        variables {
            /// Flow rate from A to B.
            q: 0.0 "m^3/s",
        }
        branches { q: A.q -> B.q; }
        equations {
            A.p - B.p == resistance * q;
        }
    }
}
