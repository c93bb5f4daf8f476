//! hydro-lib: the SimHydraulics blocks, written in the `component!` DSL and
//! laid out like the manual's library tree (`foundation/hydraulic/elements`,
//! `utilities`, ...), one block a file named after the manual's block.

pub mod catalog;
pub mod foundation;
mod network_block;
pub mod simhydraulics;
pub mod utilities;
