//! Wheel and Axle (Foundation/Mechanical/Mechanisms).
//!
//! ```text
//! v = or·r·ω,   t = −or·r·f     (t, f: torque and force into the block at A and P)
//! ```
//! or = +1 "Drives in positive direction", −1 otherwise (errata). Positive
//! directions from A to the reference and from the reference to P.

use crate::foundation::domains::{Rotational, Translational};
use hydro_macros::component;

component! {
    /// Wheel and Axle: ideal conversion between rotation and translation.
    pub WheelAndAxle {
        nodes {
            /// Axle (rotational).
            A: Rotational,
            /// Wheel rim point (translational).
            P: Translational,
        }
        parameters {
            /// Wheel radius.
            radius: 0.05 "m",
            /// Mechanism orientation.
            orientation: "Drives in positive direction" in ["Drives in positive direction", "Drives in negative direction"],
        }
        checks { radius > 0.0; }
        variables {
            /// Torque into the block at A.
            t: 0.0 "N*m",
            /// Force into the block at P.
            f: 0.0 "N",
        }
        branches {
            t: A.t -> *;
            f: P.f -> *;
        }
        intermediates {
            or = if orientation == "Drives in positive direction" { 1.0 } else { -1.0 };
        }
        equations {
            P.v == or * radius * A.w;
            t == -or * radius * f;
        }
    }
}
