//! Mass (Foundation/Mechanical/Translational Elements).
//!
//! ```text
//! F = m·dv/dt     (v absolute velocity of the port)
//! ```
//! One port, `M` (unlabeled in the manual; the errata name it M). Positive
//! direction from the port to the reference: the inertia force is positive
//! when the mass accelerates in the positive direction. The hidden initial
//! velocity (default 0) is the port velocity's high-priority start value.

use hydro_macros::component;

component! {
    /// Mass: ideal translational mass.
    pub Mass {
        nodes {
            /// The mass's port.
            M: translational,
        }
        parameters {
            /// Mass.
            mass: 1.0 "kg",
            /// Initial velocity (hidden in the manual's dialog).
            v0: 0.0 "m/s",
        }
        checks { mass > 0.0; }
        variables {
            /// Inertia force.
            f: 0.0 "N",
            /// Velocity.
            v: v0 "m/s" high,
        }
        branches { f: M.f -> *; }
        equations {
            v == M.v;
            f == mass * der(v);
        }
    }
}
