//! Physical Signals/Nonlinear Operators.

mod limits;
mod ps_dead_zone;
mod ps_saturation;

pub use ps_dead_zone::*;
pub use ps_saturation::*;
