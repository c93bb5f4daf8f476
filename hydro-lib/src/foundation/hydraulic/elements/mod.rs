//! Hydraulic Elements.

mod annular_orifice;
mod constant_volume_chamber;
mod fixed_orifice;
mod fluid_inertia;
mod hydraulic_reference;
mod linear_hydraulic_resistance;
mod orifice_with_variable_area_round_holes;
mod orifice_with_variable_area_slot;
mod pressure_compensator;
mod resistive_tube;
mod translational_hydro_mechanical_converter;
mod variable_orifice;
mod variable_volume_chamber;

pub use annular_orifice::{AnnularOrifice, AnnularOrificePorts};
pub use constant_volume_chamber::{ConstantVolumeChamber, ConstantVolumeChamberPorts};
pub use fixed_orifice::{FixedOrifice, FixedOrificePorts};
pub use fluid_inertia::{FluidInertia, FluidInertiaPorts};
pub use hydraulic_reference::{HydraulicReference, HydraulicReferencePorts};
pub use linear_hydraulic_resistance::{LinearHydraulicResistance, LinearHydraulicResistancePorts};
pub use orifice_with_variable_area_round_holes::{
    OrificeWithVariableAreaRoundHoles, OrificeWithVariableAreaRoundHolesPorts,
};
pub use orifice_with_variable_area_slot::{
    OrificeWithVariableAreaSlot, OrificeWithVariableAreaSlotPorts,
};
pub use pressure_compensator::{PressureCompensator, PressureCompensatorPorts};
pub use resistive_tube::{ResistiveTube, ResistiveTubePorts};
pub use translational_hydro_mechanical_converter::{
    TranslationalHydroMechanicalConverter, TranslationalHydroMechanicalConverterPorts,
};
pub use variable_orifice::{VariableOrifice, VariableOrificePorts};
pub use variable_volume_chamber::{VariableVolumeChamber, VariableVolumeChamberPorts};
