//! Translational Hydro-Mechanical Converter (Foundation/Hydraulic/Hydraulic Elements).
//!
//! ```text
//! q = or·A·(v_R − v_C)     (flow into port A consumed by the piston motion)
//! F = or·A·p               (transmitted from C to R)
//! ```
//! or = +1 "Acts in positive direction" (pressure at A pushes R away from C
//! in the positive direction), −1 "Acts in negative direction". Only the
//! displacement flow is here; compressibility is the chamber's (errata).

use crate::foundation::domains::{Hydraulic, Translational};
use hydro_macros::component;

component! {
    /// Translational Hydro-Mechanical Converter: hydraulic to translational energy.
    pub TranslationalHydroMechanicalConverter {
        nodes {
            /// Hydraulic port.
            A: Hydraulic,
            /// Rod port.
            R: Translational,
            /// Case port.
            C: Translational,
        }
        parameters {
            /// Piston area.
            area: 5e-4 "m^2",
            /// Converter orientation.
            orientation: "Acts in positive direction" in ["Acts in positive direction", "Acts in negative direction"],
        }
        checks { area > 0.0; }
        variables {
            /// Flow rate into port A.
            q: 0.0 "m^3/s",
            /// Force from C to R.
            f: 0.0 "N",
        }
        branches {
            q: A.q -> *;
            f: C.f -> R.f;
        }
        intermediates {
            or = if orientation == "Acts in positive direction" { 1.0 } else { -1.0 };
        }
        equations {
            q == or * area * (R.v - C.v);
            f == or * area * A.p;
        }
    }
}
