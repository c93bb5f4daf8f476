//! Hydraulic Reference (Foundation/Hydraulic/Hydraulic Elements).
//!
//! The connection to atmospheric (zero gauge) pressure: the node it is
//! connected to has p = 0 and no flow balance (the reference absorbs flow).
//! The manual leaves its port unlabeled; it is `A` here.

use crate::network_block::reference_block;

reference_block!(
    /// Hydraulic Reference: zero gauge pressure.
    HydraulicReference,
    HydraulicReferencePorts,
    "HydraulicReference",
    "Hydraulic Reference: connection to atmospheric pressure.",
    Hydraulic,
    A
);
