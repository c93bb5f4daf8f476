//! Hydraulic Utilities.

mod custom_hydraulic_fluid;
mod hydraulic_reference;

pub use custom_hydraulic_fluid::{CustomHydraulicFluid, CustomHydraulicFluidPorts};
pub use hydraulic_reference::{HydraulicReference, HydraulicReferencePorts};
