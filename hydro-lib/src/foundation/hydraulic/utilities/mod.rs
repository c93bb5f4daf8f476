//! Hydraulic Utilities.

mod custom_hydraulic_fluid;

pub use custom_hydraulic_fluid::*;
