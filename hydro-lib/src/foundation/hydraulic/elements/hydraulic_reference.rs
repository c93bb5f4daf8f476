//! Hydraulic Reference (Foundation/Hydraulic/Hydraulic Elements).
//!
//! The connection to atmospheric (zero gauge) pressure: the node it is
//! connected to has p = 0 and no flow balance (the reference absorbs flow).
//! The manual leaves its port unlabeled; it is `A` here.

use hydro_core::component::{ParamError, Role};

use crate::network_block::network_block;

/// Hydraulic Reference: zero gauge pressure.
#[derive(Clone, Debug, Default)]
pub struct HydraulicReference;

impl HydraulicReference {
    fn validate(&self) -> Result<(), Vec<ParamError>> {
        Ok(())
    }
    fn network_role(&self) -> Role {
        Role::Reference
    }
}

network_block!(
    HydraulicReference,
    HydraulicReferencePorts,
    "HydraulicReference",
    "Hydraulic Reference: connection to atmospheric pressure.",
    Hydraulic,
    A,
    &[]
);
