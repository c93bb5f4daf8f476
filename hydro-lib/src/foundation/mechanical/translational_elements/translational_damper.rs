//! Translational Damper (Foundation/Mechanical/Translational Elements).
//!
//! ```text
//! F = D·v,   v = v_R − v_C
//! ```
//! Positive direction R → C.

use hydro_macros::component;

component! {
    /// Translational Damper: ideal viscous damper.
    pub TranslationalDamper {
        nodes {
            /// Rod port.
            R: translational,
            /// Case port.
            C: translational,
        }
        parameters {
            /// Damping coefficient.
            d: 100.0 "N/(m/s)",
        }
        checks { d >= 0.0; }
        variables {
            /// Force from R to C.
            f: 0.0 "N",
        }
        branches { f: R.f -> C.f; }
        equations {
            f == d * (R.v - C.v);
        }
    }
}
