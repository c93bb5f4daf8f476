//! Rotational Elements.

mod inertia;
mod mechanical_rotational_reference;
mod rotational_damper;
mod rotational_hard_stop;
mod rotational_spring;

mod rotational_friction;
pub use inertia::{Inertia, InertiaPorts};
pub use mechanical_rotational_reference::{
    MechanicalRotationalReference, MechanicalRotationalReferencePorts,
};
pub use rotational_damper::{RotationalDamper, RotationalDamperPorts};
pub use rotational_friction::{RotationalFriction, RotationalFrictionPorts};
pub use rotational_hard_stop::{RotationalHardStop, RotationalHardStopPorts};
pub use rotational_spring::{RotationalSpring, RotationalSpringPorts};
