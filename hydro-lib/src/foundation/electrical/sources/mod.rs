//! Foundation/Electrical/Electrical Sources.

pub mod controlled_current_source;
pub mod controlled_voltage_source;
pub mod dc_current_source;
pub mod dc_voltage_source;

pub use controlled_current_source::*;
pub use controlled_voltage_source::*;
pub use dc_current_source::*;
pub use dc_voltage_source::*;
