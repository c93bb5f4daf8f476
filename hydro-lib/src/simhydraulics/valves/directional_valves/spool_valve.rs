//! The spool valve shared by the 2-, 3- and 4-Way Directional Valves: a set
//! of Variable Orifices driven by one spool displacement S, each with its own
//! orientation and initial opening, all with the valve's parameterization
//! (errata: the directional valves are composites of variable orifices).

/// Declares a directional valve: its name and doc, its hydraulic ports, and
/// its orifices as `doc orifice: from -> to, "orientation", x0_parameter;`.
/// The valve's parameters are the Variable Orifice's parameterization
/// (inherited from its partial, with the valves' maximum opening of 5 mm),
/// passed to every orifice, and one initial opening per orifice; the
/// wiring is written here once.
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
            pub $ty extends
                crate::foundation::hydraulic::elements::OrificeParameterization(
                    /// Valve maximum opening.
                    opening_max: 5e-3 "m",
                ),
                crate::foundation::hydraulic::elements::partials::VariableOrificeCoefficients
            {
                nodes {
                    $(#[doc = $node_doc] $node: Hydraulic,)*
                }
                inputs {
                    /// Spool displacement x.
                    S: "m",
                }
                parameters {
                    $(#[doc = $x0_doc] $x0: 0.0 "m",)*
                }
                components {
                    $($orifice: VariableOrifice {
                        ..OrificeParameterization,
                        ..VariableOrificeCoefficients,
                        orientation: $orientation,
                        x0: $x0,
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
