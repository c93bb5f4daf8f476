//! Physical Signals/Lookup Tables.

mod ps_lookup_table_1d;
mod ps_lookup_table_2d;

pub use ps_lookup_table_1d::*;
pub use ps_lookup_table_2d::*;
