//! Hydraulic Elements.

mod constant_volume_chamber;
mod fixed_orifice;
mod linear_hydraulic_resistance;

pub use constant_volume_chamber::ConstantVolumeChamber;
pub use fixed_orifice::FixedOrifice;
pub use linear_hydraulic_resistance::LinearHydraulicResistance;
