//! Elbow (SimHydraulics/Local Hydraulic Resistances).
//!
//! ```text
//! smoothly curved: K = 30·f_T(d)·K_corr(α),   K_corr = α·(0.0142 − 3.703e-5·α)   (α in degrees)
//! miter bend:      K = m(α)·f_T(d)            (Crane TP-410M, m = 2 … 60 for α = 0 … 90°)
//! p = K·ρ/(2A²)·q·|q|,   A = π·d²/4
//! ```
//! The Crane tables the manual cites are in `crane` (errata; the miter
//! interpolation is proposed, unverified: our choice). A composite of one
//! Local Resistance with K in both directions; part `name.resistance`.
//! Defaults: d = 0.01 m, 90°, smooth: K ≈ 0.851.

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

use super::LocalResistance;
use super::crane::elbow_k;

component! {
    /// Elbow: pressure loss of a pipe elbow.
    pub Elbow {
        nodes {
            /// Elbow inlet.
            A: Hydraulic,
            /// Elbow outlet.
            B: Hydraulic,
        }
        parameters {
            /// Elbow internal diameter.
            diameter: 0.01 "m",
            /// Elbow angle α.
            angle: 90.0 "deg",
            /// Elbow type.
            elbow_type: "Smoothly curved elbow" in ["Smoothly curved elbow", "Miter bend"],
        }
        checks {
            diameter > 0.0;
            angle > 0.0 && angle <= PI / 2.0;
        }
        components {
            resistance: LocalResistance {
                area: PI * diameter^2 / 4.0,
                k_direct: elbow_k(diameter, angle, elbow_type),
                k_reverse: elbow_k(diameter, angle, elbow_type),
            },
        }
        connections {
            connect(A, resistance.A);
            connect(B, resistance.B);
        }
    }
}
