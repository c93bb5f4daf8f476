//! Hydraulic Cylinders.

mod cylinder_frame;
mod cylinder_friction;
mod double_acting_hydraulic_cylinder;
mod single_acting_hydraulic_cylinder;

pub use cylinder_friction::*;
pub use double_acting_hydraulic_cylinder::*;
pub use single_acting_hydraulic_cylinder::*;
