//! Hydraulic Utilities (SimHydraulics).

mod hydraulic_fluid;
mod reservoir;

pub use hydraulic_fluid::{HydraulicFluid, HydraulicFluidPorts};
pub use reservoir::{Reservoir, ReservoirPorts};
