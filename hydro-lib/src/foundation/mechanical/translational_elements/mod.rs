//! Translational Elements.

mod mass;
mod mechanical_translational_reference;
mod translational_damper;
mod translational_hard_stop;
mod translational_spring;

mod translational_friction;
pub use mass::{Mass, MassPorts};
pub use mechanical_translational_reference::{
    MechanicalTranslationalReference, MechanicalTranslationalReferencePorts,
};
pub use translational_damper::{TranslationalDamper, TranslationalDamperPorts};
pub use translational_friction::{TranslationalFriction, TranslationalFrictionPorts};
pub use translational_hard_stop::{TranslationalHardStop, TranslationalHardStopPorts};
pub use translational_spring::{TranslationalSpring, TranslationalSpringPorts};
