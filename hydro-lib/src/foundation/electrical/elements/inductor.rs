//! Inductor (Foundation/Electrical/Electrical Elements).
//!
//! ```text
//! v = L·di/dt,   v = v_P − v_N,   i(0) = i0
//! ```
//! Positive direction P → N. The ideal element: Simscape's series
//! resistance and parallel conductance are left out (add a Resistor).

use crate::foundation::domains::Electrical;
use hydro_macros::component;

component! {
    /// Inductor: ideal linear inductance.
    pub Inductor {
        nodes {
            /// Positive terminal.
            P: Electrical,
            /// Negative terminal.
            N: Electrical,
        }
        parameters {
            /// Inductance.
            inductance: 1e-6 "H",
            /// Initial current from P to N.
            i0: 0.0 "A",
        }
        checks { inductance > 0.0; }
        variables {
            /// Current from P to N.
            i: i0 "A" high,
        }
        branches { i: P.i -> N.i; }
        equations {
            P.v - N.v == inductance * der(i);
        }
    }
}
