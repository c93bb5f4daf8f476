//! Foundation/Hydraulic.

pub mod elements;
pub mod sensors;
pub mod sources;
pub mod utilities;
