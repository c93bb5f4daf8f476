//! Directional Valves.

mod check_valve;
mod four_way_directional_valve;
mod pilot_operated_check_valve;
mod shuttle_valve;
mod spool_valve;
mod three_way_directional_valve;
mod two_way_directional_valve;

pub use check_valve::*;
pub use four_way_directional_valve::*;
pub use pilot_operated_check_valve::*;
pub use shuttle_valve::*;
pub use three_way_directional_valve::*;
pub use two_way_directional_valve::*;
