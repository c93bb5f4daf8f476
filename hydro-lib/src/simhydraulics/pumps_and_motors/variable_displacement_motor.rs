//! Variable-Displacement Motor (SimHydraulics/Pumps and Motors).
//!
//! ```text
//! D = D_max/x_max·sat(x, −x_max, x_max)   or   D = D_tab(x)
//! q = D·ω + k_leak·p,   T = D·p·η_mech (delivered at S),   p = p_A − p_B,   k_HP sized with D_max
//! ```
//! As the Variable-Displacement Pump (errata), with the motor's leakage sign
//! and torque; the table keeps the manual's name "Pump displacements table".

use super::machine::machine;

machine! {
    "Variable-Displacement Motor: motor whose displacement is set by the control member C.",
    VariableDisplacementMotor, A, B, leak +, torque (-displacement * p * eta_mech),
    eta_v 0.85, eta_total 0.75,
    inputs {
        /// Control member position x.
        C: "m",
    }
    parameters {
        /// Model parameterization.
        parameterization: "By maximum displacement and control member stroke" in [
            "By maximum displacement and control member stroke",
            "By displacement vs. control member position table",
        ],
        /// Maximum displacement.
        d_max: 5e-6 "m^3/rad",
        /// Maximum stroke.
        x_max: 0.005 "m",
        /// Control member positions table.
        positions: [-0.0075, -0.0025, 0.0, 0.0025, 0.0075] "m",
        /// Pump displacements table.
        displacements: [-5e-6, -3e-6, 0.0, 3e-6, 5e-6] "m^3/rad",
        /// Interpolation method.
        method: "Linear" in ["Linear", "Cubic", "Spline"],
        /// Extrapolation method.
        extrapolation: "From last 2 points" in ["From last 2 points", "From last point"],
        /// Largest |displacement| of the table (sizes the leakage in the table parameterisation).
        d_tab_max: 5e-6 "m^3/rad",
    }
    checks {
        d_max > 0.0;
        x_max > 0.0;
        d_tab_max > 0.0;
        increasing(positions);
        len(positions) == len(displacements);
    }
    intermediates {
        p = A.p - B.p;
        x_sat = if C > x_max { x_max } else if C < -x_max { -x_max } else { C };
        displacement = if parameterization == "By maximum displacement and control member stroke" {
            d_max / x_max * x_sat
        } else {
            interp1(positions, displacements, C, method, extrapolation)
        };
        d_nom = if parameterization == "By maximum displacement and control member stroke" { d_max } else { d_tab_max };
    }
}
