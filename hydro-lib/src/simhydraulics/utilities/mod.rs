//! Hydraulic Utilities (SimHydraulics).

mod hydraulic_fluid;

pub use hydraulic_fluid::{HydraulicFluid, HydraulicFluidPorts};
