//! Property correlations of the predefined fluids (temperature in °C).
//!
//! ```text
//! Walther (oils, synthetics):  ν = 10^(10^(a − b·log10(T + 273.15))) − c  \[cSt\]
//!                              K = (K_ref − k_a·ln ν)·10^(k_b·(T_ref − T))   \[bar\]
//!                              ρ = ρ_ref + ρ_a·(T − T_ref)
//! Vogel (fuels):               ν = a·exp(b/(T + 273.15 − c))
//!                              K = (K_ref + k_a·ln ν)·10^(k_b·(T_ref − T)),  ρ = ρ_ref − ρ_a·(T − T_ref)
//! Vogel (water-glycol):        ν as fuels;  K = k0 + k1·ΔT + k2·ΔT² + k3·ΔT³;  ρ = ρ_ref − ρ_a·ΔT − ρ_b·ΔT²
//! valid for pour point < T ≤ 250 °C
//! ```

use super::FluidProps;

/// Upper temperature bound of the correlations [°C].
pub const T_MAX: f64 = 250.0;

/// The correlation family of a fluid and its coefficients.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Correlation {
    /// Mineral and synthetic oils.
    Walther {
        /// Viscosity coefficient a.
        visc_a: f64,
        /// Viscosity coefficient b.
        visc_b: f64,
        /// Viscosity offset c \[cSt\].
        visc_c: f64,
        /// Bulk modulus at the reference temperature \[bar\].
        bulk_ref: f64,
        /// Bulk modulus viscosity coefficient \[bar\].
        bulk_a: f64,
        /// Bulk modulus temperature exponent [1/K].
        bulk_b: f64,
        /// Density slope \[kg/m^3/K\].
        density_a: f64,
    },
    /// Fuels.
    VogelFuel {
        /// Viscosity factor \[cSt\].
        visc_a: f64,
        /// Viscosity temperature b \[K\].
        visc_b: f64,
        /// Viscosity temperature c \[K\].
        visc_c: f64,
        /// Bulk modulus at the reference temperature \[bar\].
        bulk_ref: f64,
        /// Bulk modulus viscosity coefficient \[bar\].
        bulk_a: f64,
        /// Bulk modulus temperature exponent [1/K].
        bulk_b: f64,
        /// Density slope \[kg/m^3/K\].
        density_a: f64,
    },
    /// Water-glycol.
    VogelWater {
        /// Viscosity factor \[cSt\].
        visc_a: f64,
        /// Viscosity temperature b \[K\].
        visc_b: f64,
        /// Viscosity temperature c \[K\].
        visc_c: f64,
        /// Bulk modulus polynomial in ΔT [bar, bar/K, bar/K², bar/K³].
        bulk: [f64; 4],
        /// Density slope \[kg/m^3/K\].
        density_a: f64,
        /// Density curvature [kg/m^3/K²].
        density_b: f64,
    },
}

/// A predefined fluid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StockFluid {
    /// The dialog's name.
    pub name: &'static str,
    /// Reference temperature [°C].
    pub temp_ref: f64,
    /// Density at the reference temperature \[kg/m^3\].
    pub density_ref: f64,
    /// Pour point [°C] (exclusive lower bound of validity).
    pub pour_point: f64,
    /// The correlation.
    pub model: Correlation,
}

impl StockFluid {
    /// Density, kinematic viscosity and bulk modulus at `t_c` °C, with gas ratio `alpha`.
    pub fn properties(&self, t_c: f64, alpha: f64) -> Result<FluidProps, String> {
        if !(t_c > self.pour_point && t_c <= T_MAX) {
            return Err(format!(
                "temperature {t_c} C is outside the range of `{}` ({} C exclusive to {T_MAX} C)",
                self.name, self.pour_point
            ));
        }
        let tk = t_c + 273.15;
        let dt = t_c - self.temp_ref;
        let (nu, k_bar, rho) = match self.model {
            Correlation::Walther {
                visc_a,
                visc_b,
                visc_c,
                bulk_ref,
                bulk_a,
                bulk_b,
                density_a,
            } => {
                let nu = 10f64.powf(10f64.powf(visc_a - visc_b * tk.log10())) - visc_c;
                let k = (bulk_ref - bulk_a * nu.ln()) * 10f64.powf(bulk_b * (self.temp_ref - t_c));
                (nu, k, self.density_ref + density_a * dt)
            }
            Correlation::VogelFuel {
                visc_a,
                visc_b,
                visc_c,
                bulk_ref,
                bulk_a,
                bulk_b,
                density_a,
            } => {
                let nu = visc_a * (visc_b / (tk - visc_c)).exp();
                let k = (bulk_ref + bulk_a * nu.ln()) * 10f64.powf(bulk_b * (self.temp_ref - t_c));
                (nu, k, self.density_ref - density_a * dt)
            }
            Correlation::VogelWater {
                visc_a,
                visc_b,
                visc_c,
                bulk,
                density_a,
                density_b,
            } => {
                let nu = visc_a * (visc_b / (tk - visc_c)).exp();
                let k = bulk[0] + bulk[1] * dt + bulk[2] * dt * dt + bulk[3] * dt * dt * dt;
                (
                    nu,
                    k,
                    self.density_ref - density_a * dt - density_b * dt * dt,
                )
            }
        };
        Ok(FluidProps {
            rho,
            nu: nu * 1e-6,
            beta: k_bar * 1e5,
            alpha,
        })
    }
}
