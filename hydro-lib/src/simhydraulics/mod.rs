//! The SimHydraulics library.

pub mod hydraulic_cylinders;
pub mod pumps_and_motors;
pub mod utilities;
