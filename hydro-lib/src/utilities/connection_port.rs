//! Connection Port (Utilities).
//!
//! In the manual, a Connection Port is the boundary of a subsystem: inside,
//! it connects to one port (conserving or physical signal), and the
//! subsystem shows a port of that kind to its parent, numbered and placed
//! left or right. In hydro a subsystem is a composite (`component!` with
//! `components` and `connections`, or a Rust `Addable`): its connection
//! ports are the composite's declared `nodes`, `inputs` and `outputs`, in
//! declaration order, each tied to a part's port by `connect(PORT,
//! part.port)`; results address them as `subsystem.PORT.p`. This type holds
//! the manual's two parameters for a port declared that way, so a circuit
//! drawn from a model can keep them; it has no equations of its own.

use hydro_core::component::{ComponentInfo, ParamDefault, ParamInfo};
use hydro_core::param::OptionSet;

/// The options of [`ConnectionPort`]'s parameter `location`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum ConnectionPortLocation {
    /// "Left"
    #[default]
    Left,
    /// "Right"
    Right,
}

impl OptionSet for ConnectionPortLocation {
    const NAMES: &'static [&'static str] = &["Left", "Right"];
    const ALL: &'static [Self] = &[Self::Left, Self::Right];
    fn index(self) -> usize {
        self as usize
    }
}

/// Connection Port: a subsystem's port (number and side), as the composite declares it.
#[derive(Clone, Debug, PartialEq)]
pub struct ConnectionPort {
    /// Port number (1 for the first port; unique on a subsystem).
    pub number: u32,
    /// Port location on parent subsystem.
    pub location: ConnectionPortLocation,
}

impl Default for ConnectionPort {
    fn default() -> Self {
        ConnectionPort {
            number: 1,
            location: ConnectionPortLocation::Left,
        }
    }
}

impl ConnectionPort {
    /// The catalog's description: no ports of its own, two parameters.
    pub fn info() -> &'static ComponentInfo {
        static INFO: ComponentInfo = ComponentInfo {
            name: "ConnectionPort",
            doc: "Connection Port: a subsystem's port, declared as a composite's node, input or output.",
            nodes: &[],
            inputs: &[],
            outputs: &[],
            variables: &[],
            branches: &[],
            parameters: &[
                ParamInfo {
                    name: "number",
                    unit: "1",
                    default: ParamDefault::Integer(1),
                    declared: "1",
                    options: &[],
                    doc: "Port number.",
                },
                ParamInfo {
                    name: "location",
                    unit: "1",
                    default: ParamDefault::Option("Left"),
                    declared: "\"Left\"",
                    options: ConnectionPortLocation::NAMES,
                    doc: "Port location on parent subsystem.",
                },
            ],
            relations: &[],
            continuous: &[],
            discrete: &[],
            uses_fluid: false,
            jac_y: &[],
            jac_yp: &[],
            equations_text: "",
            dt: hydro_core::component::TimeDerivatives::NONE,
        };
        &INFO
    }
}
