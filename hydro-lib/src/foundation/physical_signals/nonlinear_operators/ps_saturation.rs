//! PS Saturation (Foundation/Physical Signals/Nonlinear Operators).
//!
//! ```text
//! y = u_upper  for u > u_upper,   y = u_lower  for u < u_lower,   y = u  otherwise
//! ```
//! Both limits are zero-crossing events; equal limits give that value.
//! Ports unlabeled: `I`, `O`.

use hydro_macros::component;

component! {
    /// PS Saturation: limits a physical signal to a range.
    pub PsSaturation {
        inputs {
            /// Input u.
            I,
        }
        outputs {
            /// Output y.
            O,
        }
        parameters {
            /// Upper limit.
            upper: 0.5,
            /// Lower limit.
            lower: -0.5,
        }
        checks { upper >= lower; }
        equations {
            O == if I > upper { upper } else if I < lower { lower } else { I };
        }
    }
}
