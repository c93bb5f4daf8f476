//! Variable Orifice (Foundation/Hydraulic/Hydraulic Elements).
//!
//! ```text
//! h = x₀ + x·or                                   (opening; or = ±1)
//! "By maximum area and opening":  A = A_max/h_max·min(h, h_max) + A_leak  for h > 0,  A_leak otherwise
//! "By area vs. opening table":    A = max(A_tab(h), A_leak)
//! both:                           q = orifice law (laminar/turbulent on p_cr, errata §0)
//! "By pressure-flow characteristic": q = Q_tab(h, p)   (rows: openings, columns: pressures)
//! p = p_A − p_B
//! ```
//! Interpretations (errata): the opening saturates at h_max in the first
//! parameterisation (the manual's area grows without bound); the leakage
//! area is additive there (as printed) and a floor with the table; the
//! tables are indexed by h = x₀ + x·or; C_D, Re_cr and A_leak serve the
//! area parameterisations only; interpolation and extrapolation default to
//! Linear and From last 2 points. The default flow-rate table as printed has
//! positive exponents (0.6e13, 0.1e12, 0.4e7, 0.8e7) where small negative
//! ones are meant; the minus signs are restored here (errata: proposed,
//! unverified; our choice). The saturation and the leakage floor are
//! continuous, so `no_event` conditions (taken where the state is, with no
//! zero crossing), as is the orifice law's regime switch; table
//! breakpoints are not. Only the tables of the chosen parameterization are
//! built and checked (the manual lists the others' parameters as unused),
//! so an area table of any length goes with the 4x4 default flow table.
//! See also: Fixed Orifice.

use crate::foundation::domains::Hydraulic;
use hydro_macros::{component, partial};

use crate::foundation::hydraulic::laws::orifice_flow;

use super::partials::{FlowPath, VariableOrificeCoefficients};

partial! {
    /// The Variable Orifice's parameterization, which the directional
    /// valves share (errata: they are composites of variable orifices):
    /// the area laws and tables and the manual's constraints on them.
    pub(crate) OrificeParameterization {
        parameters {
            /// Model parameterization.
            parameterization: "By maximum area and opening" in [
                "By maximum area and opening",
                "By area vs. opening table",
                "By pressure-flow characteristic",
            ],
            /// Maximum passage area.
            area_max: 5e-5 "m^2",
            /// Maximum opening.
            opening_max: 5e-4 "m",
            /// Tabulated openings.
            openings: [-2e-3, 0.0, 5e-3, 15e-3] "m",
            /// Tabulated passage area.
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
        }
        checks {
            area_max > 0.0;
            opening_max > 0.0;
            // the tables the parameterization uses: at least three points
            // each, areas positive (the manual's constraints); the unused
            // ones are not checked
            len(openings) >= 3 || parameterization == "By maximum area and opening";
            increasing(openings) || parameterization == "By maximum area and opening";
            len(areas) == len(openings) || parameterization != "By area vs. opening table";
            positive(areas) || parameterization != "By area vs. opening table";
            len(pressures) >= 3 || parameterization != "By pressure-flow characteristic";
            increasing(pressures) || parameterization != "By pressure-flow characteristic";
            rows(flows) == len(openings) || parameterization != "By pressure-flow characteristic";
            cols(flows) == len(pressures) || parameterization != "By pressure-flow characteristic";
        }
    }
}

component! {
    /// Variable Orifice: orifice whose area is controlled by the signal S.
    pub VariableOrifice extends FlowPath, OrificeParameterization, VariableOrificeCoefficients {
        inputs {
            /// Control member displacement x.
            S: "m",
        }
        parameters {
            /// Orifice orientation.
            orientation: "Opens in positive direction" in ["Opens in positive direction", "Opens in negative direction"],
            /// Initial opening x₀.
            x0: 0.0 "m",
        }
        intermediates {
            p = A.p - B.p;
            or = if orientation == "Opens in positive direction" { 1.0 } else { -1.0 };
            h = x0 + S * or;
            h_sat = if no_event(h > opening_max) { opening_max } else { h };
            area_linear = if no_event(h > 0.0) { area_max / opening_max * h_sat + area_leak } else { area_leak };
            // looked up only in the table parameterization, so that the
            // others do not build (nor check) the area table
            area_tab = if parameterization == "By area vs. opening table" {
                interp1(openings, areas, h, method, extrapolation)
            } else {
                area_leak
            };
            area_floored = if no_event(area_tab > area_leak) { area_tab } else { area_leak };
            area = if parameterization == "By maximum area and opening" { area_linear } else { area_floored };
        }
        equations {
            if parameterization == "By pressure-flow characteristic" {
                q == interp2(openings, pressures, flows, h, p, method, extrapolation);
            } else {
                q == orifice_flow(area, p, cd, re_cr);
            }
        }
    }
}
