//! PS-Simulink Converter (Utilities).
//!
//! Turns a physical signal (SI) into a unitless (Simulink) value in the
//! chosen unit: 2π rad/s becomes 60 with the unit `rpm`. The default unit
//! `1` applies no gain. Ports unlabeled in the manual: `I`, `O`.

use super::unit_converter::{Direction, UnitConverter, converter_block};

/// PS-Simulink Converter: physical signal in SI to a value in `unit`.
#[derive(Clone, Debug)]
pub struct PsSimulinkConverter {
    conv: UnitConverter,
}

impl Default for PsSimulinkConverter {
    fn default() -> Self {
        PsSimulinkConverter {
            conv: UnitConverter::new(Direction::FromSi),
        }
    }
}

impl PsSimulinkConverter {
    /// Unit of the output value (default `1`).
    pub fn unit(mut self, unit: &str) -> Self {
        self.conv.set_unit(unit);
        self
    }
}

converter_block!(
    type: PsSimulinkConverter,
    name: "PsSimulinkConverter",
    doc: "PS-Simulink Converter: SI to a value in `unit`."
);
