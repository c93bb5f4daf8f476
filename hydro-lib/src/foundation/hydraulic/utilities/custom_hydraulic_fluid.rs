//! Custom Hydraulic Fluid (Foundation/Hydraulic/Hydraulic Utilities).
//!
//! Supplies density, kinematic viscosity, bulk modulus and the relative
//! amount of trapped air to every block of its hydraulic loop; exactly one
//! fluid block per loop. The manual leaves the port unlabeled; it is `A`.

use hydro_core::component::Block;
use hydro_core::component::{ParamDefault, ParamError, ParamInfo, Role};
use hydro_core::fluid::FluidProps;
use hydro_core::network::{Configure, unknown_parameter};
use hydro_core::param::{Quantity, Value};

use crate::network_block::network_block;

/// Custom Hydraulic Fluid: working fluid given by its properties.
#[derive(Clone, Debug, Default)]
pub struct CustomHydraulicFluid {
    props: FluidProps,
    errors: Vec<ParamError>,
}

impl CustomHydraulicFluid {
    fn set(
        mut self,
        param: &str,
        unit: &str,
        value: Quantity,
        field: fn(&mut FluidProps) -> &mut f64,
    ) -> Self {
        match value.to_si(unit) {
            Ok(v) => *field(&mut self.props) = v,
            Err(message) => self.errors.push(ParamError {
                param: param.into(),
                message,
            }),
        }
        self
    }

    /// Fluid density (default 850 kg/m^3).
    pub fn density(self, v: impl Into<Quantity>) -> Self {
        self.set("density", "kg/m^3", v.into(), |p| &mut p.rho)
    }

    /// Kinematic viscosity (default 1.8e-5 m^2/s).
    pub fn viscosity(self, v: impl Into<Quantity>) -> Self {
        self.set("viscosity", "m^2/s", v.into(), |p| &mut p.nu)
    }

    /// Bulk modulus (default 8e8 Pa).
    pub fn bulk_modulus(self, v: impl Into<Quantity>) -> Self {
        self.set("bulk_modulus", "Pa", v.into(), |p| &mut p.beta)
    }

    /// Relative amount of trapped air (default 0.005).
    pub fn trapped_air(self, v: impl Into<Quantity>) -> Self {
        self.set("trapped_air", "1", v.into(), |p| &mut p.alpha)
    }

    fn validate(&self) -> Result<(), Vec<ParamError>> {
        let mut errs = self.errors.clone();
        let p = &self.props;
        for (name, v, ok) in [
            ("density", p.rho, p.rho > 0.0),
            ("viscosity", p.nu, p.nu > 0.0),
            ("bulk_modulus", p.beta, p.beta > 0.0),
            ("trapped_air", p.alpha, (0.0..1.0).contains(&p.alpha)),
        ] {
            if !ok {
                errs.push(ParamError {
                    param: name.into(),
                    message: format!("value {v} is out of range"),
                });
            }
        }
        if errs.is_empty() { Ok(()) } else { Err(errs) }
    }

    fn network_role(&self) -> Role {
        Role::Fluid(self.props)
    }
}

network_block!(
    CustomHydraulicFluid,
    CustomHydraulicFluidPorts,
    "CustomHydraulicFluid",
    "Custom Hydraulic Fluid: working fluid properties by value.",
    Hydraulic,
    A,
    &[
        ParamInfo {
            name: "density",
            unit: "kg/m^3",
            default: ParamDefault::Scalar(850.0),
            declared: "850.0 kg/m^3",
            options: &[],
            doc: "Fluid density."
        },
        ParamInfo {
            name: "viscosity",
            unit: "m^2/s",
            default: ParamDefault::Scalar(1.8e-5),
            declared: "1.8e-5 m^2/s",
            options: &[],
            doc: "Kinematic viscosity."
        },
        ParamInfo {
            name: "bulk_modulus",
            unit: "Pa",
            default: ParamDefault::Scalar(8e8),
            declared: "8e8 Pa",
            options: &[],
            doc: "Bulk modulus."
        },
        ParamInfo {
            name: "trapped_air",
            unit: "1",
            default: ParamDefault::Scalar(0.005),
            declared: "0.005",
            options: &[],
            doc: "Relative amount of trapped air."
        },
    ]
);

impl Configure for CustomHydraulicFluid {
    fn parameter_infos(&self) -> &'static [ParamInfo] {
        Block::info(self).parameters
    }
    fn set(&mut self, name: &str, value: &Value) -> Result<(), String> {
        let (unit, field): (&str, &mut f64) = match name {
            "density" => ("kg/m^3", &mut self.props.rho),
            "viscosity" => ("m^2/s", &mut self.props.nu),
            "bulk_modulus" => ("Pa", &mut self.props.beta),
            "trapped_air" => ("1", &mut self.props.alpha),
            _ => return Err(unknown_parameter(name, self.parameter_infos())),
        };
        *field = value.scalar()?.to_si(unit)?;
        Ok(())
    }
}
