//! Hydraulic Fluid (SimHydraulics/Hydraulic Utilities).
//!
//! Sets the working fluid of its loop from the 18 predefined fluids, at the
//! system temperature, with the relative amount of trapped air. Density,
//! viscosity and the pure-liquid bulk modulus come from MathWorks' stock-fluid
//! correlations (`hydro_core::fluid`); they depend on temperature (density
//! too, although the manual says it depends on the fluid type only: the data
//! source's correlations govern). The trapped air enters the chambers through
//! the mixture bulk modulus. The manual states no default fluid: Skydrol LD-4,
//! the first of the list, is used; the default temperature is 75 °C as the
//! manual says. The port is unlabeled in the manual; it is `A`.

use hydro_core::component::Block;
use hydro_core::component::{ParamDefault, ParamError, ParamInfo, Role};
use hydro_core::fluid::{FluidProps, stock_fluid};
use hydro_core::network::{Configure, unknown_parameter};
use hydro_core::param::{Quantity, Value};

use crate::network_block::network_block;

/// Hydraulic Fluid: working fluid chosen from the predefined fluids.
#[derive(Clone, Debug)]
pub struct HydraulicFluid {
    fluid: String,
    alpha: f64,
    temperature_c: f64,
    errors: Vec<ParamError>,
}

impl Default for HydraulicFluid {
    fn default() -> Self {
        HydraulicFluid {
            fluid: "Skydrol LD-4".into(),
            alpha: 0.005,
            temperature_c: 75.0,
            errors: Vec::new(),
        }
    }
}

impl HydraulicFluid {
    /// Hydraulic fluid: one of the 18 names of the block's list.
    pub fn fluid(mut self, name: &str) -> Self {
        self.fluid = name.into();
        self
    }

    /// Relative amount of trapped air (default 0.005).
    pub fn trapped_air(mut self, alpha: f64) -> Self {
        self.alpha = alpha;
        self
    }

    /// System temperature (default 75 °C): `(75.0, "degC")`, or kelvin as a bare number.
    pub fn temperature(mut self, t: impl Into<Quantity>) -> Self {
        let q = t.into();
        match q.to_si("K") {
            Ok(k) => self.temperature_c = k - 273.15,
            Err(message) => self.errors.push(ParamError {
                param: "temperature".into(),
                message,
            }),
        }
        self
    }

    /// The properties the block hands to its loop.
    pub fn properties(&self) -> Result<FluidProps, String> {
        stock_fluid(&self.fluid)?.properties(self.temperature_c, self.alpha)
    }

    fn validate(&self) -> Result<(), Vec<ParamError>> {
        let mut errs = self.errors.clone();
        if let Err(message) = stock_fluid(&self.fluid) {
            errs.push(ParamError {
                param: "fluid".into(),
                message,
            });
        } else if let Err(message) = self.properties() {
            errs.push(ParamError {
                param: "temperature".into(),
                message,
            });
        }
        if !(0.0..1.0).contains(&self.alpha) {
            errs.push(ParamError {
                param: "trapped_air".into(),
                message: format!("must be within [0, 1), found {}", self.alpha),
            });
        }
        if errs.is_empty() { Ok(()) } else { Err(errs) }
    }

    fn network_role(&self) -> Role {
        Role::Fluid(self.properties().unwrap_or_default())
    }
}

network_block!(
    HydraulicFluid,
    HydraulicFluidPorts,
    "HydraulicFluid",
    "Hydraulic Fluid: working fluid from the predefined list.",
    Hydraulic,
    A,
    &[
        ParamInfo {
            name: "fluid",
            unit: "1",
            default: ParamDefault::Option("Skydrol LD-4"),
            declared: "\"Skydrol LD-4\"",
            options: &[
                "Skydrol LD-4",
                "Skydrol 500B-4",
                "Skydrol-5",
                "HyJet-4A",
                "Fluid MIL-F-83282",
                "Fluid MIL-F-5606",
                "Fluid MIL-F-87257",
                "Oil-10W",
                "Oil-30W",
                "Oil-50W",
                "Oil SAE-30",
                "Oil SAE-50",
                "Transmission fluid ATF (Dexron III)",
                "ISO VG 32 (ESSO UNIVIS N 32)",
                "Gasoline",
                "Diesel fuel",
                "Jet fuel",
                "Water-Glycol 60/40",
            ],
            doc: "Hydraulic fluid."
        },
        ParamInfo {
            name: "trapped_air",
            unit: "1",
            default: ParamDefault::Scalar(0.005),
            declared: "0.005",
            options: &[],
            doc: "Relative amount of trapped air."
        },
        ParamInfo {
            name: "temperature",
            unit: "K",
            default: ParamDefault::Scalar(348.15),
            declared: "75 degC",
            options: &[],
            doc: "System temperature."
        },
    ]
);

impl Configure for HydraulicFluid {
    fn parameter_infos(&self) -> &'static [ParamInfo] {
        Block::info(self).parameters
    }
    fn set(&mut self, name: &str, value: &Value) -> Result<(), String> {
        match name {
            "fluid" => {
                let options = self.parameter_infos()[0].options;
                self.fluid = options[value.option(options)?].into();
            }
            "trapped_air" => self.alpha = value.scalar()?.to_si("1")?,
            "temperature" => self.temperature_c = value.scalar()?.to_si("K")? - 273.15,
            _ => return Err(unknown_parameter(name, self.parameter_infos())),
        }
        Ok(())
    }
}
