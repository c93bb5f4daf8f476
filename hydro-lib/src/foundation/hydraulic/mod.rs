//! Foundation/Hydraulic.

pub mod elements;
pub mod sensors_and_sources;
pub mod utilities;
