//! Hydraulic Elements.

mod fixed_orifice;

pub use fixed_orifice::FixedOrifice;
