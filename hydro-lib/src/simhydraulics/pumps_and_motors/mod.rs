//! Pumps and Motors.

mod fixed_displacement_pump;
mod hydraulic_motor;
mod machine;
mod variable_displacement_motor;
mod variable_displacement_pressure_compensated_pump;
mod variable_displacement_pump;

pub use fixed_displacement_pump::*;
pub use hydraulic_motor::*;
pub use variable_displacement_motor::*;
pub use variable_displacement_pressure_compensated_pump::*;
pub use variable_displacement_pump::*;
