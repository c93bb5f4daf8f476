//! Hydraulic Utilities (SimHydraulics).

mod hydraulic_fluid;
mod reservoir;

pub use hydraulic_fluid::*;
pub use reservoir::*;
