//! PS Dead Zone (Foundation/Physical Signals/Nonlinear Operators).
//!
//! ```text
//! y = u − u_upper   for u ≥ u_upper
//! y = u − u_lower   for u ≤ u_lower
//! y = 0             otherwise
//! ```
//! Both limits are zero-crossing events. Ports unlabeled: `I`, `O`.

use hydro_macros::component;

use super::limits::SignalLimits;

component! {
    /// PS Dead Zone: zero output within a region of the input.
    pub PsDeadZone extends SignalLimits {
        equations {
            O == if I >= upper { I - upper } else if I <= lower { I - lower } else { 0.0 };
        }
    }
}
