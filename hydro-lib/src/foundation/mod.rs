//! The Foundation library.

pub mod hydraulic;
pub mod physical_signals;
