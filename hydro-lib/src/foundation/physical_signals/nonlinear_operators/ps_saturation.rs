//! PS Saturation (Foundation/Physical Signals/Nonlinear Operators).
//!
//! ```text
//! y = u_upper  for u > u_upper,   y = u_lower  for u < u_lower,   y = u  otherwise
//! ```
//! Both limits are zero-crossing events; equal limits give that value.
//! Ports unlabeled: `I`, `O`.

use hydro_macros::component;

use super::limits::SignalLimits;

component! {
    /// PS Saturation: limits a physical signal to a range.
    pub PsSaturation extends SignalLimits {
        equations {
            O == if I > upper { upper } else if I < lower { lower } else { I };
        }
    }
}
