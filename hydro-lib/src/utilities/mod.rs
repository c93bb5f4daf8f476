//! Utilities.

mod solver_configuration;

pub use solver_configuration::{SolverConfiguration, SolverConfigurationPorts};
