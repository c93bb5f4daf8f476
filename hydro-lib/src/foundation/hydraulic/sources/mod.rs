//! Hydraulic Sources.

mod ideal_hydraulic_pressure_source;

pub use ideal_hydraulic_pressure_source::IdealHydraulicPressureSource;
