//! The SimHydraulics library.

pub mod utilities;
