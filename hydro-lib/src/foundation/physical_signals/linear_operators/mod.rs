//! Physical Signals/Linear Operators.

mod ps_integrator;

pub use ps_integrator::*;
