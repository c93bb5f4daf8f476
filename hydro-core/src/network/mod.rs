//! Circuits: blocks connected at typed ports, assembled into one DAE.

/// Settings of the Solver Configuration block of a network.
#[derive(Clone, Debug, PartialEq)]
pub struct SolverSettings {
    /// Constraint residual tolerance (relative) used at initialisation.
    pub constraint_tolerance: f64,
    /// Start the simulation from steady state.
    pub steady_state: bool,
}

impl Default for SolverSettings {
    fn default() -> Self {
        SolverSettings {
            constraint_tolerance: 1e-9,
            steady_state: false,
        }
    }
}
