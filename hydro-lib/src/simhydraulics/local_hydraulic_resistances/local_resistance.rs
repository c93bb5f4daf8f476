//! Local Resistance (SimHydraulics/Local Hydraulic Resistances).
//!
//! ```text
//! p = K·ρ/(2A²)·q·|q|,   p = p_A − p_B
//! K = K_direct (q ≥ 0), K_reverse (q < 0)        "By semi-empirical formulas"
//! K = K(Re),  Re = q·D_H/(A·ν),  D_H = √(4A/π)   "By loss coefficient vs. Re table"
//! ```
//! Interpretations (errata): the manual's undefined d is D_H = √(4A/π); Re
//! is signed (the default table covers B → A flow with negative Re); the law
//! is purely quadratic (no laminar branch in this version); the table
//! methods default to Cubic and From last point. The K switch at q = 0 is
//! continuous since q·|q| = 0 there: a `no_event` condition. Note: ∂p/∂q = 0 at q = 0, so a
//! node fed only through such resistances is singular at zero flow.
//! Elbow, Pipe Bend, the area changes and the T-junction are built from it.

use crate::foundation::domains::Hydraulic;
use hydro_macros::{component, partial};

partial! {
    /// The loss coefficient's parameterization that the Local Resistance
    /// and the area changes share: formulas, or the K(Re) table (the
    /// manual's default) with its interpolation and extrapolation.
    pub(crate) LossCoefficientTable {
        parameters {
            /// Model parameterization.
            parameterization: "By semi-empirical formulas" in ["By semi-empirical formulas", "By loss coefficient vs. Re table"],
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
            increasing(re_table);
            len(re_table) == len(k_table);
        }
    }
}

component! {
    /// Local Resistance: pressure loss of a local resistance with a loss coefficient.
    pub LocalResistance extends LossCoefficientTable {
        nodes {
            /// Resistance inlet.
            A: Hydraulic,
            /// Resistance outlet.
            B: Hydraulic,
        }
        parameters {
            /// Resistance area.
            area: 1e-4 "m^2",
            /// Pressure loss coefficient for direct flow.
            k_direct: 2.0,
            /// Pressure loss coefficient for reverse flow.
            k_reverse: 2.0,
        }
        checks {
            area > 0.0;
            k_direct > 0.0;
            k_reverse > 0.0;
        }
        fluid { rho, nu }
        variables {
            /// Flow rate from A to B.
            q: 0.0 "m^3/s",
        }
        branches { q: A.q -> B.q; }
        intermediates {
            dh = sqrt(4.0 * area / PI);
            re = q * dh / (area * nu);
            k = if parameterization == "By semi-empirical formulas" {
                if no_event(q >= 0.0) { k_direct } else { k_reverse }
            } else {
                interp1(re_table, k_table, re, method, extrapolation)
            };
        }
        equations {
            A.p - B.p == k * rho / (2.0 * area^2) * q * abs(q);
        }
    }
}
