//! Ideal Force Sensor (Foundation/Mechanical/Mechanical Sensors and Sources).
//!
//! ```text
//! F = force through the sensor from R to C,   v_R = v_C
//! ```
//! A positive force applied at R (the positive probe) gives a positive signal.

use hydro_macros::component;

component! {
    /// Ideal Force Sensor: force through it as a signal.
    pub IdealForceSensor {
        nodes {
            /// Rod port (positive probe).
            R: translational,
            /// Case port.
            C: translational,
        }
        outputs {
            /// Force from R to C.
            F: "N",
        }
        variables {
            /// Force through the sensor.
            f: 0.0 "N",
        }
        branches { f: R.f -> C.f; }
        equations {
            R.v == C.v;
            F == f;
        }
    }
}
