//! Hydraulic Cylinders.

mod cylinder_friction;
mod double_acting_hydraulic_cylinder;
mod single_acting_hydraulic_cylinder;

pub use cylinder_friction::{CylinderFriction, CylinderFrictionPorts};
pub use double_acting_hydraulic_cylinder::{
    DoubleActingHydraulicCylinder, DoubleActingHydraulicCylinderPorts,
};
pub use single_acting_hydraulic_cylinder::{
    SingleActingHydraulicCylinder, SingleActingHydraulicCylinderPorts,
};
