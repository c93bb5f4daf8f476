//! Utilities.

mod connection_port;
mod ps_simulink_converter;
mod simulink_ps_converter;
mod solver_configuration;
mod unit_converter;

pub use connection_port::{ConnectionPort, ConnectionPortLocation};
pub use ps_simulink_converter::PsSimulinkConverter;
pub use simulink_ps_converter::SimulinkPsConverter;
pub use solver_configuration::*;
pub use unit_converter::ConverterPorts;
