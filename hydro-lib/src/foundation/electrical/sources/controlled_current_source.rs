//! Controlled Current Source (Foundation/Electrical/Electrical Sources).
//!
//! ```text
//! i = I   (the physical signal, from P to N through the source)
//! ```

use crate::foundation::domains::Electrical;
use hydro_macros::component;

component! {
    /// Controlled Current Source: current set by the signal I.
    pub ControlledCurrentSource {
        nodes {
            /// Positive terminal.
            P: Electrical,
            /// Negative terminal.
            N: Electrical,
        }
        inputs {
            /// Current from P to N through the source.
            I: "A",
        }
        variables {
            /// Current from P to N through the source.
            i: 0.0 "A",
        }
        branches { i: P.i -> N.i; }
        equations {
            i == I;
        }
    }
}
