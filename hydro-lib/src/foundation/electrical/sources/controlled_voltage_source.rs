//! Controlled Voltage Source (Foundation/Electrical/Electrical Sources).
//!
//! ```text
//! v_P − v_N = V   (the physical signal, whatever the current)
//! ```
//! Positive direction P → N, as the DC Voltage Source.

use crate::foundation::domains::Electrical;
use hydro_macros::component;

component! {
    /// Controlled Voltage Source: voltage set by the signal V.
    pub ControlledVoltageSource {
        nodes {
            /// Positive terminal.
            P: Electrical,
            /// Negative terminal.
            N: Electrical,
        }
        inputs {
            /// Voltage v_P − v_N.
            V: "V",
        }
        variables {
            /// Current from P to N through the source.
            i: 0.0 "A",
        }
        branches { i: P.i -> N.i; }
        equations {
            P.v - N.v == V;
        }
    }
}
