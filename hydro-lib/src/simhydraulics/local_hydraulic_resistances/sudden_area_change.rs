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

use hydro_macros::component;

use super::LocalResistance;

component! {
    /// Sudden Area Change: sudden enlargement (A → B) or contraction (B → A).
    pub SuddenAreaChange {
        nodes {
            /// Small-diameter end.
            A: hydraulic,
            /// Large-diameter end.
            B: hydraulic,
        }
        parameters {
            /// Small diameter.
            d_small: 0.01 "m",
            /// Large diameter.
            d_large: 0.02 "m",
            /// Model parameterization.
            parameterization: "By semi-empirical formulas" in ["By semi-empirical formulas", "By loss coefficient vs. Re table"],
            /// Correction coefficient K_cor.
            k_cor: 1.0,
            /// Reynolds number vector.
            re_table: [-4000.0, -3000.0, -2000.0, -1000.0, -500.0, -200.0, -100.0, -50.0, -40.0, -30.0, -20.0, -15.0, -10.0,
                10.0, 20.0, 30.0, 40.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 5000.0, 10000.0],
            /// Loss coefficient vector.
            k_table: [0.25, 0.3, 0.65, 0.9, 0.65, 0.75, 0.9, 1.15, 1.35, 1.65, 2.3, 2.8, 3.1,
                5.0, 2.7, 1.8, 1.46, 1.3, 0.9, 0.65, 0.42, 0.3, 0.2, 0.4, 0.42, 0.25],
            /// Interpolation method.
            method: "Cubic" in ["Linear", "Cubic", "Spline"],
            /// Extrapolation method.
            extrapolation: "From last point" in ["From last 2 points", "From last point"],
        }
        checks {
            d_small > 0.0;
            d_large > d_small;
            k_cor > 0.0;
        }
        components {
            resistance: LocalResistance {
                area: PI * d_small^2 / 4.0,
                parameterization: parameterization,
                k_direct: k_cor * (1.0 - (d_small / d_large)^2)^2,
                k_reverse: k_cor * 0.5 * (1.0 - (d_small / d_large)^2)^0.75,
                re_table: re_table,
                k_table: k_table,
                method: method,
                extrapolation: extrapolation,
            },
        }
        connections {
            connect(A, resistance.A);
            connect(B, resistance.B);
        }
    }
}
