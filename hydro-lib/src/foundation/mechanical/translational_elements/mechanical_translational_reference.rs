//! Mechanical Translational Reference (Foundation/Mechanical/Translational Elements).
//!
//! A reference point (frame) of zero velocity: the node it is connected to
//! has v = 0 and no force balance. The port is unlabeled in the manual; it is `R`.

use hydro_core::component::{ParamError, Role};

use crate::network_block::network_block;

/// Mechanical Translational Reference: zero velocity.
#[derive(Clone, Debug, Default)]
pub struct MechanicalTranslationalReference;

impl MechanicalTranslationalReference {
    fn validate(&self) -> Result<(), Vec<ParamError>> {
        Ok(())
    }
    fn network_role(&self) -> Role {
        Role::Reference
    }
}

network_block!(
    MechanicalTranslationalReference,
    MechanicalTranslationalReferencePorts,
    "MechanicalTranslationalReference",
    "Mechanical Translational Reference: frame of zero velocity.",
    Translational,
    R,
    &[]
);
