//! Variable Volume Chamber (Foundation/Hydraulic/Hydraulic Elements).
//!
//! ```text
//! q = V/E·dp/dt,   V = max(V₀ + A·x·or, 1e-6 m³)
//! E = mixture bulk modulus (Constant Volume Chamber page) with the loop's E_l and α
//! ```
//! x is the signal at P (piston displacement, m); or = +1 "Increases at
//! positive", −1 "Decreases at positive". Interpretations (errata): the
//! volume is floored at 1e-6 m³ (the value is continuous, its slope
//! jumps: a `no_event` condition, with no zero crossing); only the compressibility flow is here (the
//! displacement flow is the converter's); the hidden initial pressure p0
//! (default 0) is a high-priority start value. Flow positive into the chamber.

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

use crate::foundation::hydraulic::laws::mixture_bulk_modulus;

component! {
    /// Variable Volume Chamber: hydraulic capacity of variable volume.
    pub VariableVolumeChamber {
        nodes {
            /// Chamber inlet.
            A: Hydraulic,
        }
        inputs {
            /// Piston displacement x.
            P: "m",
        }
        parameters {
            /// Piston area.
            area: 5e-4 "m^2",
            /// Chamber orientation.
            orientation: "Increases at positive" in ["Increases at positive", "Decreases at positive"],
            /// Chamber dead volume V₀ (volume at x = 0).
            dead_volume: 1e-4 "m^3",
            /// Specific heat ratio.
            n: 1.4,
            /// Initial pressure (hidden in the manual's dialog).
            p0: 0.0 "Pa",
        }
        checks {
            area > 0.0;
            dead_volume > 0.0;
            n >= 1.0 && n < 2.0;
        }
        fluid { beta, alpha }
        variables {
            /// Flow rate into the chamber.
            q: 0.0 "m^3/s",
            /// Gauge pressure in the chamber.
            p: p0 "Pa" high,
        }
        branches { q: A.q -> *; }
        intermediates {
            or = if orientation == "Increases at positive" { 1.0 } else { -1.0 };
            v_geom = dead_volume + area * P * or;
            vol = if no_event(v_geom > 1e-6) { v_geom } else { 1e-6 };
        }
        equations {
            p == A.p;
            q == vol / mixture_bulk_modulus(p, n) * der(p);
        }
    }
}
