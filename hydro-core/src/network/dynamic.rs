//! Blocks and composites by name: what model files and the `hydro` command
//! build circuits with, where the Rust API has types.
//!
//! Every block and composite of the library implements [`Configure`]
//! (parameters set by name from a [`Value`], converted to the parameter's
//! kind and unit, refused with a message otherwise) and its port handles
//! implement [`PortList`] (the ports by name). Anything that is both is an
//! [`Item`]: it can be added to a circuit from a box, and its ports come
//! back by name as [`AnyPort`]s, connected with [`Circuit::connect_any`],
//! which checks at run time what typed ports check at compile time.

use crate::component::{BlockId, Domain, Input, Output, ParamInfo, Port, domain::DomainType};
use crate::param::Value;

use super::circuit::{Addable, BuildError, Circuit};

/// A port of any kind, named at run time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AnyPort {
    /// A conserving port.
    Node {
        /// The block.
        block: BlockId,
        /// Index of the node among the block's nodes.
        index: usize,
        /// Its domain.
        domain: Domain,
    },
    /// A physical-signal input.
    Input(Input),
    /// A physical-signal output.
    Output(Output),
}

impl AnyPort {
    /// What the port is, as an error message says it.
    pub fn kind(&self) -> String {
        match self {
            AnyPort::Node { domain, .. } => format!("a {} port", domain.name()),
            AnyPort::Input(_) => "a physical-signal input".into(),
            AnyPort::Output(_) => "a physical-signal output".into(),
        }
    }
}

impl<D: DomainType> From<Port<D>> for AnyPort {
    fn from(p: Port<D>) -> Self {
        AnyPort::Node {
            block: p.block,
            index: p.index,
            domain: D::DOMAIN,
        }
    }
}

impl From<Input> for AnyPort {
    fn from(i: Input) -> Self {
        AnyPort::Input(i)
    }
}

impl From<Output> for AnyPort {
    fn from(o: Output) -> Self {
        AnyPort::Output(o)
    }
}

/// Port handles that list themselves by name (the manual's port names).
pub trait PortList {
    /// Every port with its name, in declaration order.
    fn port_list(&self) -> Vec<(&'static str, AnyPort)>;
}

/// Parameters set by name.
pub trait Configure {
    /// The parameters [`Configure::set`] accepts, with their SI units,
    /// defaults and options.
    fn parameter_infos(&self) -> &'static [ParamInfo];
    /// Sets parameter `name` to `value`, converted to SI; a value of the
    /// wrong kind or unit, or an unknown name, is refused with a message
    /// (the parameter's checks run later, when the circuit is built).
    fn set(&mut self, name: &str, value: &Value) -> Result<(), String>;
}

/// The message for a parameter name that `infos` does not hold, with the
/// nearest name if one is close.
pub fn unknown_parameter(name: &str, infos: &[ParamInfo]) -> String {
    let near = crate::param::nearest(name, infos.iter().map(|p| p.name));
    match (near, infos.is_empty()) {
        (_, true) => format!("no parameter `{name}`: the block has none"),
        (Some(n), _) => format!("no parameter `{name}`; did you mean `{n}`?"),
        (None, _) => format!(
            "no parameter `{name}`; parameters are {}",
            infos.iter().map(|p| p.name).collect::<Vec<_>>().join(", ")
        ),
    }
}

/// A block or composite that can be configured by name and added from a box.
pub trait Item: Configure {
    /// Adds the item to `circuit` under `name`; returns its ports by name.
    fn add_boxed(
        self: Box<Self>,
        circuit: &mut Circuit,
        name: &str,
    ) -> Vec<(&'static str, AnyPort)>;
}

impl<A> Item for A
where
    A: Addable + Configure,
    A::Ports: PortList,
{
    fn add_boxed(
        self: Box<Self>,
        circuit: &mut Circuit,
        name: &str,
    ) -> Vec<(&'static str, AnyPort)> {
        circuit.add(name, *self).port_list()
    }
}

impl Circuit {
    /// Connects two ports named at run time: two conserving ports of one
    /// domain, or a signal output and a signal input (either way round).
    /// `names` are the two ports' names for the error.
    pub fn connect_any(
        &mut self,
        a: AnyPort,
        b: AnyPort,
        names: (&str, &str),
    ) -> Result<(), BuildError> {
        match (a, b) {
            (
                AnyPort::Node {
                    block: ba,
                    index: ia,
                    domain: da,
                },
                AnyPort::Node {
                    block: bb,
                    index: ib,
                    domain: db,
                },
            ) => {
                if da != db {
                    return Err(BuildError::DomainMismatch(
                        names.0.into(),
                        da.name(),
                        names.1.into(),
                        db.name(),
                    ));
                }
                self.connect_nodes(ba, ia, bb, ib)
            }
            (AnyPort::Output(o), AnyPort::Input(i)) | (AnyPort::Input(i), AnyPort::Output(o)) => {
                self.connect_signal(o, i);
                Ok(())
            }
            _ => Err(BuildError::KindMismatch(
                names.0.into(),
                a.kind(),
                names.1.into(),
                b.kind(),
            )),
        }
    }
}
