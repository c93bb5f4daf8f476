//! Annular Orifice (Foundation/Hydraulic/Hydraulic Elements).
//!
//! ```text
//! q = π·R·(R − r)³·(1 + 1.5·ε²)·p / (6·ν·ρ·L),   ε = e/(R − r),   L = L₀ + x·or,   p = p_A − p_B
//! ```
//! Laminar (Hagen-Poiseuille) flow through the annulus between a round
//! orifice of radius R and an insert of radius r, with eccentricity e and
//! overlap length L. Interpretation (errata): the printed denominator
//! "6 Vp L" is 6·ν·ρ·L; or = +1 for "Positive signal increases overlap".
//! Checks 0 < r < R, 0 ≤ e < R − r (the last is the errata's proposal,
//! adopted). q is singular at L = 0; keep the overlap positive.
//! No events. See also: Fixed Orifice, Variable Orifice.

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

use super::partials::FlowPath;

component! {
    /// Annular Orifice: laminar flow through an annular gap of variable length.
    pub AnnularOrifice extends FlowPath {
        inputs {
            /// Insert displacement x.
            S: "m",
        }
        parameters {
            /// Orifice radius R.
            radius: 0.01 "m",
            /// Insert radius r.
            insert_radius: 0.0098 "m",
            /// Eccentricity e.
            eccentricity: 0.0 "m",
            /// Initial length L₀.
            length0: 0.003 "m",
            /// Orifice orientation.
            orientation: "Positive signal increases overlap" in [
                "Positive signal increases overlap",
                "Negative signal increases overlap",
            ],
        }
        checks {
            insert_radius > 0.0;
            radius > insert_radius;
            eccentricity >= 0.0 && eccentricity < radius - insert_radius;
            length0 > 0.0;
        }
        fluid { rho, nu }
        intermediates {
            or = if orientation == "Positive signal increases overlap" { 1.0 } else { -1.0 };
            overlap = length0 + S * or;
            gap = radius - insert_radius;
            eps = eccentricity / gap;
        }
        equations {
            q == PI * radius * gap^3 * (1.0 + 1.5 * eps^2) * (A.p - B.p) / (6.0 * nu * rho * overlap);
        }
    }
}
