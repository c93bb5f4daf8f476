//! Local Hydraulic Resistances.

mod crane;
mod elbow;
mod gradual_area_change;
mod local_resistance;
mod pipe_bend;
mod sudden_area_change;
mod t_junction;

pub use elbow::*;
pub use gradual_area_change::*;
pub use local_resistance::*;
pub use pipe_bend::*;
pub use sudden_area_change::*;
pub use t_junction::*;
