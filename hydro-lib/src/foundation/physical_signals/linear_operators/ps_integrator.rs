//! PS Integrator (Foundation/Physical Signals/Linear Operators).
//!
//! ```text
//! y(t) = ∫ u dt + y₀,   i.e.  dy/dt = u,  y(t₀) = y₀
//! ```
//! One continuous state, the output; its initial condition is honoured.
//! The input is declared per second of the output's unit (dimensional analysis).
//! Ports unlabeled in the manual: `I`, `O`.

use hydro_macros::component;

component! {
    /// PS Integrator: integrates a physical signal.
    pub PsIntegrator {
        inputs {
            /// Input u (the rate of the output: its unit per second).
            I: "1/s",
        }
        outputs {
            /// Output y (the state).
            O,
        }
        parameters {
            /// Initial Condition y₀.
            y0: 0.0,
        }
        variables {
            /// Output y (the state).
            O: y0 high,
        }
        equations {
            der(O) == I;
        }
    }
}
