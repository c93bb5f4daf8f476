//! Hydraulic Sensors.

mod ideal_hydraulic_pressure_sensor;

pub use ideal_hydraulic_pressure_sensor::IdealHydraulicPressureSensor;
