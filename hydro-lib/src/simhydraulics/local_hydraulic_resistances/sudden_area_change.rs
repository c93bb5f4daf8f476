//! Sudden Area Change (SimHydraulics/Local Hydraulic Resistances).
//!
//! ```text
//! K_SE = K_cor·(1 − A_S/A_L)²          (A → B: sudden expansion)
//! K_SC = K_cor·0.5·(1 − A_S/A_L)^0.75  (B → A: sudden contraction)
//! p = K·ρ/(2A_S²)·q·|q|                (a Local Resistance of the small area)
//! ```
//! A composite: one Local Resistance of the small area A_S = π·d_S²/4 (its
//! D_H and Re are the small pipe's), with K_SE for direct and K_SC for
//! reverse flow, or the K(Re) table (errata). The part is `name.resistance`.

use crate::foundation::domains::Hydraulic;
use hydro_macros::{component, partial};

use super::LocalResistance;
use super::local_resistance::LossCoefficientTable;

partial! {
    /// What the Sudden and the Gradual Area Change share: the two ends
    /// and diameters, and the correction coefficient of the semi-empirical
    /// formulas.
    pub(crate) AreaChange {
        nodes {
            /// Small-diameter end.
            A: Hydraulic,
            /// Large-diameter end.
            B: Hydraulic,
        }
        parameters {
            /// Small diameter.
            d_small: 0.01 "m",
            /// Large diameter.
            d_large: 0.02 "m",
            /// Correction coefficient K_cor.
            k_cor: 1.0,
        }
        checks {
            d_small > 0.0;
            d_large > d_small;
            k_cor > 0.0;
        }
    }
}

component! {
    /// Sudden Area Change: sudden enlargement (A → B) or contraction (B → A).
    pub SuddenAreaChange extends AreaChange, LossCoefficientTable {
        components {
            resistance: LocalResistance {
                area: PI * d_small^2 / 4.0,
                k_direct: k_cor * (1.0 - (d_small / d_large)^2)^2,
                k_reverse: k_cor * 0.5 * (1.0 - (d_small / d_large)^2)^0.75,
                ..LossCoefficientTable,
            },
        }
        connections {
            connect(A, resistance.A);
            connect(B, resistance.B);
        }
    }
}
