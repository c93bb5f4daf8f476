//! Ideal Translational Velocity Source (Foundation/Mechanical/Mechanical Sensors and Sources).
//!
//! ```text
//! v_R − v_C = S
//! ```
//! Positive direction R → C; the force through the source adapts.

use hydro_macros::component;

component! {
    /// Ideal Translational Velocity Source: relative velocity set by the signal S.
    pub IdealTranslationalVelocitySource {
        nodes {
            /// Rod port.
            R: translational,
            /// Case port.
            C: translational,
        }
        inputs {
            /// Velocity v_R − v_C.
            S: "m/s",
        }
        variables {
            /// Force through the source, from R to C.
            f: 0.0 "N",
        }
        branches { f: R.f -> C.f; }
        equations {
            R.v - C.v == S;
        }
    }
}
