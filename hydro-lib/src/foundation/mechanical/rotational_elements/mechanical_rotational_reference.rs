//! Mechanical Rotational Reference (Foundation/Mechanical/Rotational Elements).
//!
//! A reference of zero angular velocity: the node it is connected to has
//! ω = 0 and no torque balance. The port is unlabeled in the manual; it is `R`.

use crate::network_block::reference_block;

reference_block!(
    /// Mechanical Rotational Reference: zero angular velocity.
    MechanicalRotationalReference,
    MechanicalRotationalReferencePorts,
    "MechanicalRotationalReference",
    "Mechanical Rotational Reference: frame of zero angular velocity.",
    Rotational,
    R
);
