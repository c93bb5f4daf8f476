//! Mechanical Translational Reference (Foundation/Mechanical/Translational Elements).
//!
//! A reference point (frame) of zero velocity: the node it is connected to
//! has v = 0 and no force balance. The port is unlabeled in the manual; it is `R`.

use crate::network_block::reference_block;

reference_block!(
    /// Mechanical Translational Reference: zero velocity.
    MechanicalTranslationalReference,
    MechanicalTranslationalReferencePorts,
    "MechanicalTranslationalReference",
    "Mechanical Translational Reference: frame of zero velocity.",
    Translational,
    R
);
