//! Ideal Hydraulic Pressure Sensor (Foundation/Hydraulic/Hydraulic Sensors and Sources).
//!
//! ```text
//! P = p_A − p_B,   q = 0
//! ```
//! Positive direction A → B; the sensor draws no flow.

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

component! {
    /// Ideal Hydraulic Pressure Sensor: pressure differential as a signal.
    pub IdealHydraulicPressureSensor {
        nodes {
            /// Sensor inlet.
            A: Hydraulic,
            /// Sensor outlet.
            B: Hydraulic,
        }
        outputs {
            /// Pressure differential p_A − p_B.
            P: "Pa",
        }
        variables {
            /// Flow rate through the sensor (zero).
            q: 0.0 "m^3/s",
        }
        branches { q: A.q -> B.q; }
        equations {
            q == 0.0;
            P == A.p - B.p;
        }
    }
}
