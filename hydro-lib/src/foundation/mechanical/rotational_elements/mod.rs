//! Rotational Elements.

mod inertia;
mod mechanical_rotational_reference;
mod rotational_damper;
mod rotational_hard_stop;
mod rotational_spring;

mod rotational_friction;
pub use inertia::*;
pub use mechanical_rotational_reference::*;
pub use rotational_damper::*;
pub use rotational_friction::*;
pub use rotational_hard_stop::*;
pub use rotational_spring::*;
