//! Fluid properties handed to every block of a hydraulic loop.

/// Atmospheric pressure used by the gas-mixture bulk modulus [Pa].
pub const P_ATM: f64 = 101_325.0;

/// Properties of the working fluid of one hydraulic loop (SI units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FluidProps {
    /// Density [kg/m^3].
    pub rho: f64,
    /// Kinematic viscosity [m^2/s].
    pub nu: f64,
    /// Bulk modulus of the pure liquid [Pa].
    pub beta: f64,
    /// Relative amount of entrained (nondissolved) gas, at atmospheric pressure [1].
    pub alpha: f64,
}

impl Default for FluidProps {
    /// The Custom Hydraulic Fluid block's defaults.
    fn default() -> Self {
        FluidProps {
            rho: 850.0,
            nu: 1.8e-5,
            beta: 8e8,
            alpha: 0.005,
        }
    }
}
