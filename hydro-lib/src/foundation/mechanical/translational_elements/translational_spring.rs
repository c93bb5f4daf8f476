//! Translational Spring (Foundation/Mechanical/Translational Elements).
//!
//! ```text
//! F = K·x,   dx/dt = v_R − v_C,   x(0) = x_init
//! ```
//! Positive direction R → C: the force is positive when it acts from R to C
//! (transmitted through the spring). The deformation x is the state.

use hydro_macros::component;

component! {
    /// Translational Spring: ideal linear spring.
    pub TranslationalSpring {
        nodes {
            /// Rod port.
            R: translational,
            /// Case port.
            C: translational,
        }
        parameters {
            /// Spring rate.
            k: 1000.0 "N/m",
            /// Initial deformation.
            x0: 0.0 "m",
        }
        checks { k > 0.0; }
        variables {
            /// Force from R to C.
            f: 0.0 "N",
            /// Deformation.
            x: x0 "m" high,
        }
        branches { f: R.f -> C.f; }
        equations {
            der(x) == R.v - C.v;
            f == k * x;
        }
    }
}
