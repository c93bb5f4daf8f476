//! Utilities.

mod connection_port;
mod ps_simulink_converter;
mod simulink_ps_converter;
mod solver_configuration;
mod unit_converter;

pub use connection_port::ConnectionPort;
pub use ps_simulink_converter::PsSimulinkConverter;
pub use simulink_ps_converter::SimulinkPsConverter;
pub use solver_configuration::{SolverConfiguration, SolverConfigurationPorts};
pub use unit_converter::ConverterPorts;
