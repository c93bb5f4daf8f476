//! PS Add (Foundation/Physical Signals/Functions).
//!
//! ```text
//! y = u₁ + u₂
//! ```
//! The manual leaves the ports unlabeled: inputs `I1`, `I2`, output `O`.
//! Physical signals carry SI values of any unit; the block does not constrain it.

use hydro_macros::component;

component! {
    /// PS Add: sum of two physical signals.
    pub PsAdd {
        inputs {
            /// First input u₁.
            I1,
            /// Second input u₂.
            I2,
        }
        outputs {
            /// Output y.
            O,
        }
        equations {
            O == I1 + I2;
        }
    }
}
