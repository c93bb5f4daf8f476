//! Ideal Translational Motion Sensor (Foundation/Mechanical/Mechanical Sensors and Sources).
//!
//! ```text
//! V = v_R − v_C,   dP/dt = v_R − v_C,   P(0) = initial position;  no force drawn
//! ```
//! Positive direction R → C.

use hydro_macros::component;

component! {
    /// Ideal Translational Motion Sensor: relative velocity and position as signals.
    pub IdealTranslationalMotionSensor {
        nodes {
            /// Rod port (positive probe).
            R: translational,
            /// Case port.
            C: translational,
        }
        outputs {
            /// Relative velocity.
            V: "m/s",
            /// Relative position (the state).
            P: "m",
        }
        parameters {
            /// Initial position.
            x0: 0.0 "m",
        }
        variables {
            /// Force through the sensor (zero).
            f: 0.0 "N",
            /// Relative position.
            P: x0 "m" high,
        }
        branches { f: R.f -> C.f; }
        equations {
            f == 0.0;
            V == R.v - C.v;
            der(P) == R.v - C.v;
        }
    }
}
