//! PS Divide (Foundation/Physical Signals/Functions).
//!
//! ```text
//! y = u₁ ÷ u₂   (the manual's 'outputs the difference' is a documentation error)
//! ```
//! The manual leaves the ports unlabeled: inputs `I1`, `I2`, output `O`.
//! Physical signals carry SI values of any unit; the block does not constrain it.

use hydro_macros::component;

component! {
    /// PS Divide: quotient of two physical signals.
    pub PsDivide {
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
            O == I1 / I2;
        }
    }
}
