//! Hydraulic Sensors and Sources.

mod ideal_hydraulic_flow_rate_sensor;
mod ideal_hydraulic_flow_rate_source;
mod ideal_hydraulic_pressure_sensor;
mod ideal_hydraulic_pressure_source;

pub use ideal_hydraulic_flow_rate_sensor::*;
pub use ideal_hydraulic_flow_rate_source::*;
pub use ideal_hydraulic_pressure_sensor::*;
pub use ideal_hydraulic_pressure_source::*;
