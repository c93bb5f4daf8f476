//! The Foundation library.

pub mod hydraulic;
