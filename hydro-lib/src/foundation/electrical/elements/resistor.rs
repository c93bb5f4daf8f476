//! Resistor (Foundation/Electrical/Electrical Elements).
//!
//! ```text
//! v = R·i,   v = v_P − v_N
//! ```
//! Positive direction P → N.

use crate::foundation::domains::Electrical;
use hydro_macros::component;

component! {
    /// Resistor: linear electrical resistance.
    pub Resistor {
        nodes {
            /// Positive terminal.
            P: Electrical,
            /// Negative terminal.
            N: Electrical,
        }
        parameters {
            /// Resistance.
            resistance: 1.0 "Ohm",
        }
        checks { resistance > 0.0; }
        variables {
            /// Current from P to N.
            i: 0.0 "A",
        }
        branches { i: P.i -> N.i; }
        equations {
            P.v - N.v == resistance * i;
        }
    }
}
