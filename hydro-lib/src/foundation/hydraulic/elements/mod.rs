//! Hydraulic Elements.

mod constant_volume_chamber;
mod fixed_orifice;
mod hydraulic_reference;
mod linear_hydraulic_resistance;
mod translational_hydro_mechanical_converter;
mod variable_orifice;
mod variable_volume_chamber;

pub use constant_volume_chamber::ConstantVolumeChamber;
pub use fixed_orifice::FixedOrifice;
pub use hydraulic_reference::{HydraulicReference, HydraulicReferencePorts};
pub use linear_hydraulic_resistance::LinearHydraulicResistance;
pub use translational_hydro_mechanical_converter::{
    TranslationalHydroMechanicalConverter, TranslationalHydroMechanicalConverterPorts,
};
pub use variable_orifice::{VariableOrifice, VariableOrificePorts};
pub use variable_volume_chamber::{VariableVolumeChamber, VariableVolumeChamberPorts};
