//! Circuits: blocks connected at typed ports, assembled into one DAE.
//!
//! [`Circuit`] collects named blocks and connections; [`Circuit::build`]
//! runs the structural checks and returns a [`Network`], the flattened
//! F(t, y, y') = 0 with one across variable per connected node set (zero for
//! a set tied to a reference), one balance equation per free node set, and
//! every block's own variables and equations.

mod alias;
mod assemble;
mod circuit;
mod dynamic;
mod index;
mod linearize;
mod simulate;

pub use assemble::Network;
pub use circuit::{Addable, BuildError, Circuit, Connectable};
pub use dynamic::{AnyPort, Configure, Item, PortList, unknown_parameter};
pub use index::IndexReduction;
pub use linearize::{Bode, Complex, Linearization, Mode, OperatingPoint, StateSpace, linearize};
pub use simulate::{MAX_ORDER, SimError, SimOptions, simulate, simulate_observed};

/// Settings of the Solver Configuration block of a network.
#[derive(Clone, Debug, PartialEq)]
pub struct SolverSettings {
    /// Constraint residual tolerance (relative) used at initialisation.
    pub constraint_tolerance: f64,
    /// Start the simulation from steady state.
    pub steady_state: bool,
    /// Enable automatic function scaling: each equation's residual is
    /// measured against its own size at initialisation.
    pub function_scaling: bool,
}

impl Default for SolverSettings {
    fn default() -> Self {
        SolverSettings {
            constraint_tolerance: 1e-9,
            steady_state: false,
            function_scaling: false,
        }
    }
}
