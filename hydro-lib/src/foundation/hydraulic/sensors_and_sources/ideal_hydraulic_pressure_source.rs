//! Ideal Hydraulic Pressure Source (Foundation/Hydraulic/Hydraulic Sensors and Sources).
//!
//! ```text
//! p_P − p_T = S   (whatever the flow rate)
//! ```
//! Positive direction P → T: the flow rate is positive if it flows from P
//! to T through the source.

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

component! {
    /// Ideal Hydraulic Pressure Source: pressure differential set by the signal S.
    pub IdealHydraulicPressureSource {
        nodes {
            /// Source outlet.
            P: Hydraulic,
            /// Source inlet.
            T: Hydraulic,
        }
        inputs {
            /// Pressure differential p_P − p_T.
            S: "Pa",
        }
        variables {
            /// Flow rate from P to T through the source.
            q: 0.0 "m^3/s",
        }
        branches { q: P.q -> T.q; }
        equations {
            P.p - T.p == S;
        }
    }
}
