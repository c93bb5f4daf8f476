//! The spool valve shared by the 2-, 3- and 4-Way Directional Valves: a set
//! of Variable Orifices driven by one spool displacement S, each with its own
//! orientation and initial opening, all with the valve's parameterization
//! (errata: the directional valves are composites of variable orifices).

/// Declares a directional valve: its name and doc, its hydraulic ports, and
/// its orifices as `doc orifice: from -> to, "orientation", x0_parameter;`.
/// The parameter list (the Variable Orifice's, with one initial opening per
/// orifice) and the wiring are written here once.
macro_rules! spool_valve {
    (
        doc $doc:literal, name $ty:ident,
        nodes { $($node_doc:literal $node:ident),* $(,)? }
        orifices {
            $($x0_doc:literal $orifice:ident: $from:ident -> $to:ident, orientation $orientation:literal, opening $x0:ident;)*
        }
    ) => {
        hydro_macros::component! {
            #[doc = $doc]
            pub $ty {
                nodes {
                    $(#[doc = $node_doc] $node: hydraulic,)*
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
                    $(#[doc = $x0_doc] $x0: 0.0 "m",)*
                    /// Critical Reynolds number.
                    re_cr: 12.0,
                    /// Leakage area.
                    area_leak: 1e-12 "m^2",
                }
                // the Variable Orifice's constraints, said here so that an
                // error names the valve's parameter, not a hidden orifice
                checks {
                    area_max > 0.0;
                    opening_max > 0.0;
                    cd > 0.0;
                    re_cr > 0.0;
                    area_leak > 0.0;
                    len(openings) >= 3 || parameterization == "By maximum area and opening";
                    positive(areas) || parameterization != "By area vs. opening table";
                }
                components {
                    $($orifice: VariableOrifice {
                        parameterization: parameterization,
                        area_max: area_max,
                        opening_max: opening_max,
                        openings: openings,
                        areas: areas,
                        pressures: pressures,
                        flows: flows,
                        method: method,
                        extrapolation: extrapolation,
                        orientation: $orientation,
                        cd: cd,
                        x0: $x0,
                        re_cr: re_cr,
                        area_leak: area_leak,
                    },)*
                }
                connections {
                    $(
                        connect($from, $orifice.A);
                        connect($to, $orifice.B);
                        connect(S, $orifice.S);
                    )*
                }
            }
        }
    };
}

pub(crate) use spool_valve;
