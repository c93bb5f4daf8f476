//! Ideal Force Source (Foundation/Mechanical/Mechanical Sensors and Sources).
//!
//! ```text
//! F = S   (acting from C to R),   v = v_R − v_C
//! ```
//! Positive direction C → R: a positive signal is a force acting from C to R.

use hydro_macros::component;

component! {
    /// Ideal Force Source: force set by the signal S.
    pub IdealForceSource {
        nodes {
            /// Rod port.
            R: translational,
            /// Case port.
            C: translational,
        }
        inputs {
            /// Force from C to R.
            S: "N",
        }
        variables {
            /// Force through the source, from C to R.
            f: 0.0 "N",
        }
        branches { f: C.f -> R.f; }
        equations {
            f == S;
        }
    }
}
