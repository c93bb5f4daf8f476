//! The SimHydraulics library.

pub mod hydraulic_cylinders;
pub mod utilities;
