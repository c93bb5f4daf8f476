//! Ideal Hydraulic Flow Rate Sensor (Foundation/Hydraulic/Hydraulic Sensors and Sources).
//!
//! ```text
//! Q = q,   p_A = p_B
//! ```
//! Positive direction A → B: Q is positive for flow from A to B. An ideal
//! sensor: no pressure drop.

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

component! {
    /// Ideal Hydraulic Flow Rate Sensor: flow rate through it as a signal.
    pub IdealHydraulicFlowRateSensor {
        nodes {
            /// Sensor inlet.
            A: Hydraulic,
            /// Sensor outlet.
            B: Hydraulic,
        }
        outputs {
            /// Flow rate from A to B.
            Q: "m^3/s",
        }
        variables {
            /// Flow rate through the sensor.
            q: 0.0 "m^3/s",
        }
        branches { q: A.q -> B.q; }
        equations {
            A.p == B.p;
            Q == q;
        }
    }
}
