//! Foundation/Mechanical.

pub mod sensors_and_sources;
pub mod translational_elements;
