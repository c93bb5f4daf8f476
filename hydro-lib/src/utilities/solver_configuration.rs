//! Solver Configuration (Utilities).
//!
//! The network's solver settings. At most one per network; a network without
//! one runs with the defaults (an architecture decision: the manual requires
//! the block, we do not make its absence an error). The manual's port domain
//! is unspecified; the port is hydraulic here.
//!
//! - Constraint Residual Tolerance (relative, default 1e-9): once the initial
//!   conditions (and every restart after an event) are consistent, each
//!   equation's residual must be at most this times the size of its terms
//!   (the linearised Σ|∂F/∂y|·|y| + |∂F/∂y'|·|y'|, at least 1 in SI units);
//!   full Newton iterations continue until it is, or the run fails naming
//!   the equation.
//! - Enable automatic function scaling (default off; the manual states no
//!   default, errata: proposed, unverified): the size of an equation is not
//!   floored at 1, so equations in small units (flow balances in m^3/s) are
//!   held to the same relative tolerance as the others.
//! - Start simulation from steady state (default off, errata: proposed,
//!   unverified): the initial state solves F(t0, y, 0) = 0, with
//!   pseudo-transient continuation when plain Newton fails.

use hydro_core::component::Block;
use hydro_core::component::{ParamDefault, ParamError, ParamInfo, Role};
use hydro_core::network::{Configure, SolverSettings, unknown_parameter};
use hydro_core::param::Value;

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

    /// Enable automatic function scaling (default off).
    pub fn function_scaling(mut self, on: bool) -> Self {
        self.settings.function_scaling = on;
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
    &[
        ParamInfo {
            name: "constraint_tolerance",
            unit: "1",
            default: ParamDefault::Scalar(1e-9),
            declared: "1e-9",
            options: &[],
            doc: "Constraint Residual Tolerance."
        },
        ParamInfo {
            name: "function_scaling",
            unit: "1",
            default: ParamDefault::Option("off"),
            declared: "\"off\"",
            options: &["off", "on"],
            doc: "Enable automatic function scaling."
        },
        ParamInfo {
            name: "steady_state",
            unit: "1",
            default: ParamDefault::Option("off"),
            declared: "\"off\"",
            options: &["off", "on"],
            doc: "Start simulation from steady state."
        }
    ]
);

impl Configure for SolverConfiguration {
    fn parameter_infos(&self) -> &'static [ParamInfo] {
        Block::info(self).parameters
    }
    fn set(&mut self, name: &str, value: &Value) -> Result<(), String> {
        let s = &mut self.settings;
        match name {
            "constraint_tolerance" => s.constraint_tolerance = value.scalar()?.to_si("1")?,
            "function_scaling" => s.function_scaling = value.boolean()?,
            "steady_state" => s.steady_state = value.boolean()?,
            _ => return Err(unknown_parameter(name, self.parameter_infos())),
        }
        Ok(())
    }
}
