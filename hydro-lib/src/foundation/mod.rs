//! The Foundation library.

pub mod domains;
pub mod electrical;
pub mod hydraulic;
pub mod mechanical;
pub mod physical_signals;
