//! DC Current Source (Foundation/Electrical/Electrical Sources).
//!
//! ```text
//! i = i0   (from P to N through the source, whatever the voltage)
//! ```

use crate::foundation::domains::Electrical;
use hydro_macros::component;

component! {
    /// DC Current Source: constant current through the source.
    pub DcCurrentSource {
        nodes {
            /// Positive terminal.
            P: Electrical,
            /// Negative terminal.
            N: Electrical,
        }
        parameters {
            /// Constant current from P to N through the source.
            i0: 1.0 "A",
        }
        variables {
            /// Current from P to N through the source.
            i: 0.0 "A",
        }
        branches { i: P.i -> N.i; }
        equations {
            i == i0;
        }
    }
}
