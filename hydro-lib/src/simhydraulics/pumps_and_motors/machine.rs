//! The displacement machine shared by every pump and motor: ideal
//! displacement flow D·ω with a laminar leakage, and the shaft torque with
//! the mechanical efficiency.
//!
//! ```text
//! q = D·ω ∓ k_leak·p                   (− pump, + motor)
//! t = D·p/η_mech  (pump: torque drawn at S)   t = −D·p·η_mech  (motor: torque delivered at S)
//! k_leak = k_HP/ν,   k_HP = D_nom·ω_nom·(1 − η_V)·ν_nom/p_nom,   η_mech = η_total/η_V
//! ```
//! (ρ cancels in the manual's k_leak = k_HP/(ν·ρ)·ρ form, per the errata.)
//! D_nom is the constant displacement the leakage is sized with: the
//! displacement of a fixed machine, the maximum displacement of a variable
//! one (errata). t is the torque into the machine at S, so for a motor the
//! delivered torque D·p·η_mech appears with a minus sign; the power balance
//! t·ω = q·p/η (pump) and −t·ω = η·q·p (motor, no leakage) holds.

/// Declares a pump or motor: its name and doc, ports (inlet → outlet), the
/// leakage sign, the torque law, and the block's own parameters, checks,
/// inputs and intermediates; the latter define `p` (the manual's pressure
/// differential), `displacement` (D) and `d_nom` (the displacement the
/// leakage is sized with).
macro_rules! machine {
    (
        doc $doc:literal, name $ty:ident, inlet $inlet:ident, outlet $outlet:ident, leak $leak:tt, torque $torque:tt,
        eta_v $eta_v:literal, eta_total $eta_t:literal,
        inputs { $($inputs:tt)* }
        parameters { $($params:tt)* }
        checks { $($checks:tt)* }
        intermediates { $($inter:tt)* }
    ) => {
        hydro_macros::component! {
            #[doc = $doc]
            pub $ty {
                nodes {
                    /// Inlet.
                    $inlet: Hydraulic,
                    /// Outlet.
                    $outlet: Hydraulic,
                    /// Shaft.
                    S: Rotational,
                }
                inputs { $($inputs)* }
                parameters {
                    $($params)*
                    /// Volumetric efficiency.
                    eta_v: $eta_v,
                    /// Total efficiency.
                    eta_total: $eta_t,
                    /// Nominal pressure.
                    p_nom: 1e7 "Pa",
                    /// Nominal angular velocity.
                    w_nom: 188.0 "rad/s",
                    /// Nominal kinematic viscosity.
                    nu_nom: 18.0 "cSt",
                }
                checks {
                    $($checks)*
                    eta_v > 0.0 && eta_v <= 1.0;
                    eta_total > 0.0 && eta_total <= eta_v;
                    p_nom > 0.0;
                    w_nom > 0.0;
                    nu_nom > 0.0;
                }
                fluid { nu }
                variables {
                    /// Flow rate from inlet to outlet.
                    q: 0.0 "m^3/s",
                    /// Torque into the machine at S.
                    t: 0.0 "N*m",
                }
                branches {
                    q: $inlet.q -> $outlet.q;
                    t: S.t -> *;
                }
                intermediates {
                    $($inter)*
                    k_leak = d_nom * w_nom * (1.0 - eta_v) * nu_nom / (p_nom * nu);
                    eta_mech = eta_total / eta_v;
                }
                equations {
                    q == displacement * S.w $leak k_leak * p;
                    t == $torque;
                }
            }
        }
    };
}

pub(crate) use machine;

/// A fixed-displacement machine (the Fixed-Displacement Pump and the
/// Hydraulic Motor): the displacement D, positive, which also sizes the
/// leakage; `pressure` is the manual's pressure differential of the
/// machine, `displacement` the doc of D.
macro_rules! fixed_machine {
    (doc $doc:literal, name $ty:ident, inlet $inlet:ident, outlet $outlet:ident, leak $leak:tt, torque $torque:tt, pressure $p:tt, displacement $ddoc:literal) => {
        $crate::simhydraulics::pumps_and_motors::machine::machine! {
            doc $doc,
            name $ty, inlet $inlet, outlet $outlet, leak $leak, torque $torque,
            eta_v 0.92, eta_total 0.8,
            inputs {}
            parameters {
                #[doc = $ddoc]
                d: 5e-6 "m^3/rad",
            }
            checks { d > 0.0; }
            intermediates {
                p = $p;
                displacement = d;
                d_nom = d;
            }
        }
    };
}

pub(crate) use fixed_machine;

/// A variable-displacement machine (the Variable-Displacement Pump and
/// Motor): the displacement set by the control member C, either
/// D_max/x_max·sat(x, −x_max, x_max) or a table D(x); `pressure` is the
/// manual's pressure differential of the machine.
macro_rules! variable_machine {
    (doc $doc:literal, name $ty:ident, inlet $inlet:ident, outlet $outlet:ident, leak $leak:tt, torque $torque:tt, pressure $p:tt) => {
        $crate::simhydraulics::pumps_and_motors::machine::machine! {
            doc $doc,
            name $ty, inlet $inlet, outlet $outlet, leak $leak, torque $torque,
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
                p = $p;
                x_sat = if C > x_max { x_max } else if C < -x_max { -x_max } else { C };
                displacement = if parameterization == "By maximum displacement and control member stroke" {
                    d_max / x_max * x_sat
                } else {
                    interp1(positions, displacements, C, method, extrapolation)
                };
                d_nom = if parameterization == "By maximum displacement and control member stroke" { d_max } else { d_tab_max };
            }
        }
    };
}

pub(crate) use variable_machine;
