//! Hydraulic Elements.

mod annular_orifice;
mod constant_volume_chamber;
mod fixed_orifice;
mod fluid_inertia;
mod hydraulic_reference;
mod linear_hydraulic_resistance;
mod orifice_with_variable_area_round_holes;
mod orifice_with_variable_area_slot;
pub mod partials;
mod pressure_compensator;
mod resistive_tube;
mod translational_hydro_mechanical_converter;
mod variable_orifice;
mod variable_volume_chamber;

pub use annular_orifice::*;
pub use constant_volume_chamber::*;
pub use fixed_orifice::*;
pub use fluid_inertia::*;
pub use hydraulic_reference::*;
pub use linear_hydraulic_resistance::*;
pub use orifice_with_variable_area_round_holes::*;
pub use orifice_with_variable_area_slot::*;
pub use pressure_compensator::*;
pub use resistive_tube::*;
pub use translational_hydro_mechanical_converter::*;
pub use variable_orifice::*;
pub use variable_volume_chamber::*;
