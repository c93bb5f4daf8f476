//! Pressure Reducing Valve (SimHydraulics/Valves/Pressure Control Valves).
//!
//! A composite, after the errata (the schematic is lost): one Pressure
//! Compensator from A to B whose control port X senses the outlet B and
//! whose Y is at the reference, so the control pressure is the outlet gauge
//! pressure p_B:
//! ```text
//! A = A_max (p_B ≤ p_set),  A_max − (A_max − A_leak)·(p_B − p_set)/p_reg,  A_leak (p_B ≥ p_set + p_reg)
//! q = orifice law on p_A − p_B (errata §0)
//! ```
//! Parts: `name.compensator`, `name.reference`.

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

use crate::foundation::hydraulic::elements::{HydraulicReference, PressureCompensator};

component! {
    /// Pressure Reducing Valve: keeps the outlet pressure at its setting.
    pub PressureReducingValve {
        nodes {
            /// Valve inlet.
            A: Hydraulic,
            /// Valve outlet.
            B: Hydraulic,
        }
        parameters {
            /// Maximum passage area.
            area_max: 1e-4 "m^2",
            /// Valve pressure setting.
            p_set: 5e6 "Pa",
            /// Valve regulation range.
            p_reg: 5e5 "Pa",
            /// Flow discharge coefficient.
            cd: 0.7,
            /// Critical Reynolds number.
            re_cr: 12.0,
            /// Leakage area.
            area_leak: 1e-12 "m^2",
        }
        components {
            compensator: PressureCompensator {
                area_max: area_max,
                p_set: p_set,
                p_reg: p_reg,
                cd: cd,
                re_cr: re_cr,
                area_leak: area_leak,
            },
            reference: HydraulicReference {},
        }
        connections {
            connect(A, compensator.A);
            connect(B, compensator.B);
            connect(B, compensator.X);
            connect(compensator.Y, reference.A);
        }
    }
}
