//! hydro-lib: the SimHydraulics blocks, written in the `component!` DSL and
//! laid out like the manual's library tree.

pub mod foundation;
