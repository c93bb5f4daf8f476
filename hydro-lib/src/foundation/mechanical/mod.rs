//! Foundation/Mechanical.

pub mod mechanisms;
pub mod rotational_elements;
pub mod sensors_and_sources;
mod templates;
pub mod translational_elements;
