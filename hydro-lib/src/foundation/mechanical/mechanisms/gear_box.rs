//! Gear Box (Foundation/Mechanical/Mechanisms).
//!
//! ```text
//! ω_S = N·ω_O,   t_O = −N·t_S     (t_S, t_O: torques into the box at S and O)
//! ```
//! Ideal (lossless): ω_S·t_S + ω_O·t_O = 0. N ≠ 0, either sign (errata).
//! Positive directions from S to the reference and from the reference to O.

use crate::foundation::domains::Rotational;
use hydro_macros::component;

component! {
    /// Gear Box: ideal gear pair of ratio N.
    pub GearBox {
        nodes {
            /// Input shaft.
            S: Rotational,
            /// Output shaft.
            O: Rotational,
        }
        parameters {
            /// Gear ratio N.
            ratio: 5.0,
        }
        checks { ratio != 0.0; }
        variables {
            /// Torque into the box at S.
            t_s: 0.0 "N*m",
            /// Torque into the box at O.
            t_o: 0.0 "N*m",
        }
        branches {
            t_s: S.t -> *;
            t_o: O.t -> *;
        }
        equations {
            S.w == ratio * O.w;
            t_o == -ratio * t_s;
        }
    }
}
