//! The SimHydraulics library.

pub mod accumulators;
pub mod hydraulic_cylinders;
pub mod local_hydraulic_resistances;
pub mod pipelines;
pub mod pumps_and_motors;
pub mod utilities;
pub mod valves;
