//! Ideal Hydraulic Flow Rate Source (Foundation/Hydraulic/Hydraulic Sensors and Sources).
//!
//! ```text
//! q = S,   p = p_T − p_P
//! ```
//! Positive direction T → P: the flow rate S is positive if it flows from T
//! through the source to P, whatever the pressure differential.

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

component! {
    /// Ideal Hydraulic Flow Rate Source: flow rate set by the signal S.
    pub IdealHydraulicFlowRateSource {
        nodes {
            /// Source inlet.
            T: Hydraulic,
            /// Source outlet.
            P: Hydraulic,
        }
        inputs {
            /// Flow rate from T to P.
            S: "m^3/s",
        }
        variables {
            /// Flow rate from T to P through the source.
            q: 0.0 "m^3/s",
        }
        branches { q: T.q -> P.q; }
        equations {
            q == S;
        }
    }
}
