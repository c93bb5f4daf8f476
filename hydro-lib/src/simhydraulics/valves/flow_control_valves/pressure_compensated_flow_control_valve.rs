//! Pressure-Compensated Flow Control Valve (SimHydraulics/Valves/Flow Control Valves).
//!
//! A composite, after the errata (the illustration is lost):
//! ```text
//! A ─[Pressure Compensator: X at n, Y at B]─ n ─[control orifice, opening h = x₀ + C]─ B
//! ```
//! The compensator throttles until the orifice's drop p_n − p_B is near the
//! set differential; its maximum area is 1.5 × the orifice maximum area. The
//! control orifice is a Variable Orifice with the valve's parameterization
//! (maximum area and opening, or the area table), orientation +1: a positive
//! C opens. Interpretations (errata): the ports are A, B and the signal C
//! (the manual copies X, Y from the compensator); x₀ counts once; in the
//! first parameterisation the Variable Orifice adds the leakage to the area
//! (A_max/h_max·min(h, h_max) + A_leak) where the errata propose a floor
//! max(…, A_leak) — a difference of at most A_leak. Checked: p_reg < Δp_set.
//! Parts: `name.compensator`, `name.orifice`.

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

use crate::foundation::hydraulic::elements::{PressureCompensator, VariableOrifice};

component! {
    /// Pressure-Compensated Flow Control Valve: flow set by C, independent of the pressure drop.
    pub PressureCompensatedFlowControlValve {
        nodes {
            /// Valve inlet.
            A: Hydraulic,
            /// Valve outlet.
            B: Hydraulic,
        }
        inputs {
            /// Control member displacement.
            C: "m",
        }
        parameters {
            /// Model parameterization.
            parameterization: "By maximum area and opening" in ["By maximum area and opening", "By area vs. opening table"],
            /// Orifice maximum area.
            area_max: 5e-5 "m^2",
            /// Orifice maximum opening.
            opening_max: 5e-4 "m",
            /// Tabulated orifice openings.
            openings: [-2e-3, 0.0, 5e-3, 15e-3] "m",
            /// Tabulated orifice area.
            areas: [1e-12, 4e-12, 1e-5, 1.02e-5] "m^2",
            /// Interpolation method.
            method: "Linear" in ["Linear", "Cubic", "Spline"],
            /// Extrapolation method.
            extrapolation: "From last 2 points" in ["From last 2 points", "From last point"],
            /// Pressure differential across the orifice.
            dp_set: 6e5 "Pa",
            /// Pressure reducing valve regulation range.
            p_reg: 5e4 "Pa",
            /// Flow discharge coefficient.
            cd: 0.7,
            /// Initial opening.
            x0: 0.0 "m",
            /// Critical Reynolds number.
            re_cr: 12.0,
            /// Leakage area.
            area_leak: 1e-12 "m^2",
        }
        checks {
            p_reg < dp_set;
        }
        components {
            compensator: PressureCompensator {
                area_max: 1.5 * area_max,
                p_set: dp_set,
                p_reg: p_reg,
                cd: cd,
                re_cr: re_cr,
                area_leak: area_leak,
            },
            orifice: VariableOrifice {
                parameterization: parameterization,
                area_max: area_max,
                opening_max: opening_max,
                openings: openings,
                areas: areas,
                method: method,
                extrapolation: extrapolation,
                cd: cd,
                x0: x0,
                re_cr: re_cr,
                area_leak: area_leak,
            },
        }
        connections {
            connect(A, compensator.A);
            connect(compensator.B, orifice.A);
            connect(compensator.X, orifice.A);
            connect(B, orifice.B);
            connect(B, compensator.Y);
            connect(C, orifice.S);
        }
    }
}
