//! DC Voltage Source (Foundation/Electrical/Electrical Sources).
//!
//! ```text
//! v_P − v_N = v0   (whatever the current)
//! ```
//! Positive direction P → N: the current is positive if it flows from P to
//! N through the source (negative while the source delivers power).

use crate::foundation::domains::Electrical;
use hydro_macros::component;

component! {
    /// DC Voltage Source: constant voltage between its terminals.
    pub DcVoltageSource {
        nodes {
            /// Positive terminal.
            P: Electrical,
            /// Negative terminal.
            N: Electrical,
        }
        parameters {
            /// Constant voltage v_P − v_N.
            v0: 1.0 "V",
        }
        variables {
            /// Current from P to N through the source.
            i: 0.0 "A",
        }
        branches { i: P.i -> N.i; }
        equations {
            P.v - N.v == v0;
        }
    }
}
