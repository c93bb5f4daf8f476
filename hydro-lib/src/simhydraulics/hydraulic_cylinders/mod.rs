//! Hydraulic Cylinders.

mod single_acting_hydraulic_cylinder;

pub use single_acting_hydraulic_cylinder::{
    SingleActingHydraulicCylinder, SingleActingHydraulicCylinderPorts,
};
