//! Foundation/Hydraulic.

pub mod elements;
