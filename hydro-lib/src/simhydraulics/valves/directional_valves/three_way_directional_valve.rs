//! 3-Way Directional Valve (SimHydraulics/Valves/Directional Valves).
//!
//! ```text
//! P → A: h = x_PA0 + x;   A → T: h = x_AT0 − x
//! each orifice: the Variable Orifice law of the valve's parameterization
//! ```
//! A composite. Two Variable Orifices (errata): P → A with orientation +1 and initial
//! opening x_PA0, A → T with orientation −1 and x_AT0; both with the valve's
//! parameterization.
//! The default flow table's positive exponents are read as lost minus signs
//! (errata: proposed, unverified; our choice). Orifices: `name.orifice_pa`, `name.orifice_at`.

use hydro_macros::component;

use crate::foundation::hydraulic::elements::VariableOrifice;

component! {
    /// 3-Way Directional Valve: directional valve built of variable orifices.
    pub ThreeWayDirectionalValve {
        nodes {
            /// Pressure supply.
            P: hydraulic,
            /// Return to tank.
            T: hydraulic,
            /// Actuator port A.
            A: hydraulic,
        }
        inputs {
            /// Spool displacement x.
            S: "m",
        }
        parameters {
            /// Model parameterization.
            parameterization: "By maximum area and opening" in [
                "By maximum area and opening",
                "By area vs. opening table",
                "By pressure-flow characteristic",
            ],
            /// Valve passage maximum area.
            area_max: 5e-5 "m^2",
            /// Valve maximum opening.
            opening_max: 5e-3 "m",
            /// Tabulated valve openings.
            openings: [-2e-3, 0.0, 5e-3, 15e-3] "m",
            /// Tabulated valve passage area.
            areas: [1e-12, 4e-12, 1e-5, 1.02e-5] "m^2",
            /// Tabulated pressure differentials.
            pressures: [-5e6, -2e6, 2e6, 5e6] "Pa",
            /// Tabulated flow rates (rows: openings, columns: pressure differentials).
            flows: [
                [-1e-12, -0.6e-13, 0.6e-13, 0.1e-12],
                [-0.8e-7, -0.4e-7, 0.4e-7, 0.8e-7],
                [-2.5e-3, -1.03e-3, 1e-3, 2.4e-3],
                [-2.58e-3, -1.032e-3, 1.06e-3, 2.47e-3],
            ] "m^3/s",
            /// Interpolation method.
            method: "Linear" in ["Linear", "Cubic", "Spline"],
            /// Extrapolation method.
            extrapolation: "From last 2 points" in ["From last 2 points", "From last point"],
            /// Flow discharge coefficient.
            cd: 0.7,
            /// Orifice P-A initial opening.
            x0_pa: 0.0 "m",
            /// Orifice A-T initial opening.
            x0_at: 0.0 "m",
            /// Critical Reynolds number.
            re_cr: 12.0,
            /// Leakage area.
            area_leak: 1e-12 "m^2",
        }
        components {
            orifice_pa: VariableOrifice {
                parameterization: parameterization,
                area_max: area_max,
                opening_max: opening_max,
                openings: openings,
                areas: areas,
                pressures: pressures,
                flows: flows,
                method: method,
                extrapolation: extrapolation,
                orientation: "Opens in positive direction",
                cd: cd,
                x0: x0_pa,
                re_cr: re_cr,
                area_leak: area_leak,
            },
            orifice_at: VariableOrifice {
                parameterization: parameterization,
                area_max: area_max,
                opening_max: opening_max,
                openings: openings,
                areas: areas,
                pressures: pressures,
                flows: flows,
                method: method,
                extrapolation: extrapolation,
                orientation: "Opens in negative direction",
                cd: cd,
                x0: x0_at,
                re_cr: re_cr,
                area_leak: area_leak,
            },
        }
        connections {
            connect(P, orifice_pa.A);
            connect(A, orifice_pa.B);
            connect(S, orifice_pa.S);
            connect(A, orifice_at.A);
            connect(T, orifice_at.B);
            connect(S, orifice_at.S);
        }
    }
}
