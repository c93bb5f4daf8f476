//! The unit conversion shared by the Simulink-PS and PS-Simulink Converters:
//! `O = I·factor + offset` (to SI) or its inverse (from SI), with the unit
//! given as a name or expression of the unit registry (`rpm`, `rad/s`,
//! `degC`, `1` for none). These blocks carry no physics, so they implement
//! hydro-core's `Block` directly rather than through the DSL.

use hydro_core::component::{ComponentInfo, Eval, ParamError};
use hydro_core::signal::{SISO_INPUTS, SISO_OUTPUTS, SISO_VARIABLES};
use hydro_units::default_registry;

/// Which way a converter converts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Direction {
    /// Simulink value in `unit` → physical signal in SI.
    ToSi,
    /// Physical signal in SI → Simulink value in `unit`.
    FromSi,
}

/// A unit converter with one input `I` and one output `O`.
#[derive(Clone, Debug)]
pub(crate) struct UnitConverter {
    unit: String,
    factor: f64,
    offset: f64,
    direction: Direction,
}

impl UnitConverter {
    pub(crate) fn new(direction: Direction) -> Self {
        UnitConverter {
            unit: "1".into(),
            factor: 1.0,
            offset: 0.0,
            direction,
        }
    }

    pub(crate) fn set_unit(&mut self, unit: &str) {
        self.unit = unit.into();
    }

    /// Output for input `u`.
    fn map(&self, u: f64) -> f64 {
        match self.direction {
            Direction::ToSi => u * self.factor + self.offset,
            Direction::FromSi => (u - self.offset) / self.factor,
        }
    }

    /// d(output)/d(input).
    fn slope(&self) -> f64 {
        match self.direction {
            Direction::ToSi => self.factor,
            Direction::FromSi => 1.0 / self.factor,
        }
    }
}

/// Port handles of a unit converter: those of any one-in, one-out signal block.
pub type ConverterPorts = hydro_core::signal::PassPorts;

/// Implements the converter blocks around a `UnitConverter` field `conv`.
macro_rules! converter_block {
    (type: $ty:ident, name: $name:literal, doc: $doc:literal) => {
        impl hydro_core::component::Block for $ty {
            fn info(&self) -> &'static hydro_core::component::ComponentInfo {
                static INFO: hydro_core::component::ComponentInfo =
                    $crate::utilities::unit_converter::info($name, $doc);
                &INFO
            }
            fn prepare(&mut self) -> Result<(), Vec<hydro_core::component::ParamError>> {
                self.conv.prepare()
            }
            fn start(&self, y: &mut [f64]) {
                y[0] = 0.0;
            }
            fn residual(&self, e: &hydro_core::component::Eval, r: &mut [f64]) {
                self.conv.residual(e, r)
            }
            fn jacobian(&self, _e: &hydro_core::component::Eval, jy: &mut [f64], _jyp: &mut [f64]) {
                self.conv.jacobian(jy)
            }
            fn zero_crossings(&self, _e: &hydro_core::component::Eval, _g: &mut [f64]) {}
            fn time_derivative(&self, e: &hydro_core::component::Eval, r: &mut [f64]) {
                self.conv.time_derivative(e, r)
            }
            fn time_derivative_jacobian(
                &self,
                _e: &hydro_core::component::Eval,
                _jy: &mut [f64],
                jyp: &mut [f64],
            ) {
                self.conv.jacobian(jyp)
            }
            fn parameter_values(&self) -> Vec<(&'static str, String)> {
                vec![("unit", self.conv.unit_name().to_string())]
            }
        }

        impl hydro_core::network::Configure for $ty {
            fn parameter_infos(&self) -> &'static [hydro_core::component::ParamInfo] {
                hydro_core::component::Block::info(self).parameters
            }
            fn set(&mut self, name: &str, value: &hydro_core::param::Value) -> Result<(), String> {
                match (name, value) {
                    ("unit", hydro_core::param::Value::Text(unit)) => {
                        self.conv.set_unit(unit);
                        Ok(())
                    }
                    ("unit", _) => Err("expects a unit expression (text)".into()),
                    _ => Err(hydro_core::network::unknown_parameter(
                        name,
                        self.parameter_infos(),
                    )),
                }
            }
        }

        impl hydro_core::component::Component for $ty {
            type Ports = $crate::utilities::unit_converter::ConverterPorts;
            fn ports(block: hydro_core::component::BlockId) -> Self::Ports {
                hydro_core::signal::PassPorts::of(block)
            }
        }
    };
}

pub(crate) use converter_block;

impl UnitConverter {
    pub(crate) fn prepare(&mut self) -> Result<(), Vec<ParamError>> {
        match default_registry().parse(&self.unit) {
            Ok(u) => {
                self.factor = u.factor;
                self.offset = u.offset;
                Ok(())
            }
            Err(e) => Err(vec![ParamError {
                param: "unit".into(),
                message: e.to_string(),
            }]),
        }
    }

    pub(crate) fn residual(&self, e: &Eval, r: &mut [f64]) {
        // slots: input I (0), output O (1)
        r[0] = e.y[1] - self.map(e.y[0]);
    }

    /// d/dt of the residual: O' − slope·I' (the map is affine).
    pub(crate) fn time_derivative(&self, e: &Eval, r: &mut [f64]) {
        r[0] = e.yp[1] - self.slope() * e.yp[0];
    }

    pub(crate) fn jacobian(&self, jy: &mut [f64]) {
        jy[0] = -self.slope();
        jy[1] = 1.0;
    }

    pub(crate) fn unit_name(&self) -> &str {
        &self.unit
    }
}

pub(crate) const fn info(name: &'static str, doc: &'static str) -> ComponentInfo {
    ComponentInfo {
        name,
        doc,
        nodes: &[],
        inputs: SISO_INPUTS,
        outputs: SISO_OUTPUTS,
        variables: SISO_VARIABLES,
        branches: &[],
        parameters: &[hydro_core::component::ParamInfo {
            name: "unit",
            unit: "1",
            default: hydro_core::component::ParamDefault::Option("1"),
            declared: "\"1\"",
            options: &[],
            doc: "Unit: a unit name or expression (e.g. rpm, rad/s); 1 for none.",
        }],
        relations: &[],
        continuous: &[],
        discrete: &[],
        uses_fluid: false,
        jac_y: &[(0, 0), (0, 1)],
        jac_yp: &[],
        equations_text: "r0 = O - convert(I)\n  d/d I = -slope\n  d/d O = 1.0\ndt r0 = der(O) - slope*der(I)\n  d/d der(I) = -slope\n  d/d der(O) = 1.0\n",
        dt: hydro_core::signal::SISO_DT,
    }
}
