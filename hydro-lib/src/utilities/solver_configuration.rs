//! Solver Configuration (Utilities).
//!
//! The network's solver settings: constraint residual tolerance and
//! "Start simulation from steady state". At most one per network; a network
//! without one runs with the defaults (an architecture decision: the manual
//! requires the block, we do not make its absence an error). The manual's
//! port domain is unspecified; the port is hydraulic here. "Enable automatic
//! function scaling" is not implemented yet.

use hydro_core::component::{ParamDefault, ParamError, ParamInfo, Role};
use hydro_core::network::SolverSettings;

use crate::network_block::network_block;

/// Solver Configuration: physical network environment and solver settings.
#[derive(Clone, Debug, Default)]
pub struct SolverConfiguration {
    settings: SolverSettings,
}

impl SolverConfiguration {
    /// Constraint Residual Tolerance (default 1e-9).
    pub fn constraint_tolerance(mut self, v: f64) -> Self {
        self.settings.constraint_tolerance = v;
        self
    }

    /// Start simulation from steady state (default off).
    pub fn steady_state(mut self, on: bool) -> Self {
        self.settings.steady_state = on;
        self
    }

    fn validate(&self) -> Result<(), Vec<ParamError>> {
        if self.settings.constraint_tolerance > 0.0 {
            Ok(())
        } else {
            Err(vec![ParamError {
                param: "constraint_tolerance".into(),
                message: "must be positive".into(),
            }])
        }
    }

    fn network_role(&self) -> Role {
        Role::SolverConfiguration(self.settings.clone())
    }
}

network_block!(
    SolverConfiguration,
    SolverConfigurationPorts,
    "SolverConfiguration",
    "Solver Configuration: network solver settings.",
    Hydraulic,
    A,
    &[ParamInfo {
        name: "constraint_tolerance",
        unit: "1",
        default: ParamDefault::Scalar(1e-9),
        options: &[],
        doc: "Constraint Residual Tolerance."
    }]
);
