//! Gradual Area Change (SimHydraulics/Local Hydraulic Resistances).
//!
//! ```text
//! K_GE = 2.6·sin(α/2)·K_SE  (α < 45°),   K_SE           (α ≥ 45°)     A → B: expansion
//! K_GC = 1.6·sin(α/2)·K_SC  (α < 45°),   √sin(α/2)·K_SC (α ≥ 45°)     B → A: contraction
//! K_SE = K_cor·(1 − A_S/A_L)²,   K_SC = K_cor·0.5·(1 − A_S/A_L)^0.75
//! ```
//! α is the full cone angle. A composite of one Local Resistance of the
//! small area, as the Sudden Area Change (errata); the small-angle branch
//! is α < 45° (the manual prints ≤; the value is continuous in neither
//! case: K jumps in the *parameter* at 45°, not an event). The default
//! table is the manual's. The part is `name.resistance`.

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

use super::LocalResistance;
use super::local_resistance::LossCoefficientTable;
use super::sudden_area_change::AreaChange;

component! {
    /// Gradual Area Change: conical enlargement (A → B) or contraction (B → A).
    pub GradualAreaChange extends AreaChange, LossCoefficientTable {
        parameters {
            /// Cone angle α.
            angle: 30.0 "deg",
        }
        checks {
            angle > 0.0 && angle <= PI;
        }
        components {
            resistance: LocalResistance {
                area: PI * d_small^2 / 4.0,
                k_direct: if angle < PI / 4.0 {
                    2.6 * sin(angle / 2.0) * k_cor * (1.0 - (d_small / d_large)^2)^2
                } else {
                    k_cor * (1.0 - (d_small / d_large)^2)^2
                },
                k_reverse: if angle < PI / 4.0 {
                    1.6 * sin(angle / 2.0) * k_cor * 0.5 * (1.0 - (d_small / d_large)^2)^0.75
                } else {
                    sqrt(sin(angle / 2.0)) * k_cor * 0.5 * (1.0 - (d_small / d_large)^2)^0.75
                },
                ..LossCoefficientTable,
            },
        }
        connections {
            connect(A, resistance.A);
            connect(B, resistance.B);
        }
    }
}
