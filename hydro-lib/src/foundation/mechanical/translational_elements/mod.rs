//! Translational Elements.

mod mass;
mod mechanical_translational_reference;
mod translational_damper;
mod translational_hard_stop;
mod translational_spring;

mod translational_friction;
pub use mass::*;
pub use mechanical_translational_reference::*;
pub use translational_damper::*;
pub use translational_friction::*;
pub use translational_hard_stop::*;
pub use translational_spring::*;
