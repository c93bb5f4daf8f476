//! Local Hydraulic Resistances.

mod crane;
mod elbow;
mod gradual_area_change;
mod local_resistance;
mod pipe_bend;
mod sudden_area_change;
mod t_junction;

pub use elbow::{Elbow, ElbowPorts};
pub use gradual_area_change::{GradualAreaChange, GradualAreaChangePorts};
pub use local_resistance::{LocalResistance, LocalResistancePorts};
pub use pipe_bend::{PipeBend, PipeBendPorts};
pub use sudden_area_change::{SuddenAreaChange, SuddenAreaChangePorts};
pub use t_junction::{TJunction, TJunctionPorts};
