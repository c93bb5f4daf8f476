//! PS Gain (Foundation/Physical Signals/Functions).
//!
//! ```text
//! y = K·u
//! ```
//! The manual prints no equation (its figure is lost) and no default for
//! Gain; the default here is 1. Ports unlabeled in the manual: `I`, `O`.

use hydro_macros::component;

component! {
    /// PS Gain: multiplies a physical signal by a constant.
    pub PsGain {
        inputs {
            /// Input u.
            I,
        }
        outputs {
            /// Output y.
            O,
        }
        parameters {
            /// Gain (positive or negative; default not stated in the manual: 1).
            gain: 1.0,
        }
        equations {
            O == gain * I;
        }
    }
}
