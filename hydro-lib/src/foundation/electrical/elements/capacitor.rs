//! Capacitor (Foundation/Electrical/Electrical Elements).
//!
//! ```text
//! i = C·dv/dt,   v = v_P − v_N,   v(0) = v0
//! ```
//! Positive direction P → N. The ideal element: Simscape's series
//! resistance and parallel conductance are left out (add a Resistor).

use crate::foundation::domains::Electrical;
use hydro_macros::component;

component! {
    /// Capacitor: ideal linear capacitance.
    pub Capacitor {
        nodes {
            /// Positive terminal.
            P: Electrical,
            /// Negative terminal.
            N: Electrical,
        }
        parameters {
            /// Capacitance.
            capacitance: 1e-6 "F",
            /// Initial voltage v_P − v_N.
            v0: 0.0 "V",
        }
        checks { capacitance > 0.0; }
        variables {
            /// Current from P to N.
            i: 0.0 "A",
            /// Voltage v_P − v_N.
            v: v0 "V" high,
        }
        branches { i: P.i -> N.i; }
        equations {
            v == P.v - N.v;
            i == capacitance * der(v);
        }
    }
}
