//! Fluid Inertia (Foundation/Hydraulic/Hydraulic Elements).
//!
//! ```text
//! p = ρ·L/A·dq/dt,   p = p_A − p_B
//! ```
//! Positive direction A → B. The hidden "Initial flow rate" (default 0) is
//! the flow's high-priority start value (errata).

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

component! {
    /// Fluid Inertia: pressure differential due to the fluid's inertia in a passage.
    pub FluidInertia {
        nodes {
            /// Passage inlet.
            A: Hydraulic,
            /// Passage outlet.
            B: Hydraulic,
        }
        parameters {
            /// Passage area.
            area: 8e-5 "m^2",
            /// Passage length.
            length: 1.0 "m",
            /// Initial flow rate (hidden in the manual's dialog).
            q0: 0.0 "m^3/s",
        }
        checks {
            area > 0.0;
            length > 0.0;
        }
        fluid { rho }
        variables {
            /// Flow rate from A to B.
            q: q0 "m^3/s" high,
        }
        branches { q: A.q -> B.q; }
        equations {
            A.p - B.p == rho * length / area * der(q);
        }
    }
}
