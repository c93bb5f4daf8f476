//! Translational Hard Stop (Foundation/Mechanical/Translational Elements).
//!
//! ```text
//! F = K_p·(δ − g_p) + D_p·(v_R − v_C)   for δ > g_p
//! F = 0                                 for g_n ≤ δ ≤ g_p
//! F = K_n·(δ − g_n) + D_n·(v_R − v_C)   for δ < g_n
//! dδ/dt = v_R − v_C,  δ(0) = 0
//! ```
//! Interpretation (errata): the manual prints the contact force as K·δ,
//! which jumps by K·g at contact; the continuous penetration form K·(δ − g)
//! is used. δ is a state measured from the initial position. The damping
//! acts over the whole contact, also while separating (the force can become
//! tensile, as the manual warns). Both bounds are zero-crossing events.
//! Defaults as the manual prints them (±0.005 m, 10e6 N/m, 150 N·s/m).
//! Positive direction R → C.

use hydro_macros::component;

component! {
    /// Translational Hard Stop: double-sided stop with stiffness and damping.
    pub TranslationalHardStop {
        nodes {
            /// Rod port.
            R: translational,
            /// Case port.
            C: translational,
        }
        parameters {
            /// Upper bound g_p.
            upper: 0.005 "m",
            /// Lower bound g_n.
            lower: -0.005 "m",
            /// Contact stiffness at upper bound.
            k_upper: 10e6 "N/m",
            /// Contact stiffness at lower bound.
            k_lower: 10e6 "N/m",
            /// Contact damping at upper bound.
            d_upper: 150.0 "N*s/m",
            /// Contact damping at lower bound.
            d_lower: 150.0 "N*s/m",
        }
        checks {
            upper > lower;
            k_upper > 0.0;
            k_lower > 0.0;
            d_upper >= 0.0;
            d_lower >= 0.0;
        }
        variables {
            /// Contact force from R to C.
            f: 0.0 "N",
            /// Relative displacement x_R − x_C from the initial position.
            delta: 0.0 "m" high,
        }
        branches { f: R.f -> C.f; }
        intermediates {
            v = R.v - C.v;
        }
        equations {
            der(delta) == v;
            f == if delta > upper {
                k_upper * (delta - upper) + d_upper * v
            } else if delta < lower {
                k_lower * (delta - lower) + d_lower * v
            } else {
                0.0
            };
        }
    }
}
