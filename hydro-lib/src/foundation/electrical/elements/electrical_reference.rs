//! Electrical Reference (Foundation/Electrical/Electrical Elements).
//!
//! The connection to electrical ground: the node it is connected to has
//! v = 0 and no current balance (the reference absorbs current).

use crate::network_block::reference_block;

reference_block!(
    /// Electrical Reference: zero voltage.
    ElectricalReference,
    ElectricalReferencePorts,
    "ElectricalReference",
    "Electrical Reference: connection to electrical ground.",
    Electrical,
    A
);
