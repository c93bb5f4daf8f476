//! Simulink-PS Converter (Utilities).
//!
//! Turns a unitless (Simulink) value into a physical signal: with the unit
//! `rpm`, an input of 60 becomes 2π rad/s (SI). The default unit `1` passes
//! the value unchanged (the destination's SI unit is meant). Ports
//! unlabeled in the manual: `I`, `O`.

use super::unit_converter::{Direction, UnitConverter, converter_block};

/// Simulink-PS Converter: unitless value to physical signal in SI.
#[derive(Clone, Debug)]
pub struct SimulinkPsConverter {
    conv: UnitConverter,
}

impl Default for SimulinkPsConverter {
    fn default() -> Self {
        SimulinkPsConverter {
            conv: UnitConverter::new(Direction::ToSi),
        }
    }
}

impl SimulinkPsConverter {
    /// Unit of the input value (default `1`).
    pub fn unit(mut self, unit: &str) -> Self {
        self.conv.set_unit(unit);
        self
    }
}

converter_block!(
    type: SimulinkPsConverter,
    name: "SimulinkPsConverter",
    doc: "Simulink-PS Converter: value in `unit` to SI."
);
