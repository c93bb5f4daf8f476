//! Fluid properties handed to every block of a hydraulic loop: the 18
//! predefined fluids (`stock`), and the mixture bulk modulus with
//! entrained gas ([`mixture_bulk_modulus`]).

mod stock;
mod stock_model;

pub use stock::STOCK_FLUIDS;
pub use stock_model::{Correlation, StockFluid, T_MAX};

/// The predefined fluid named `name` (the Hydraulic Fluid block's list).
pub fn stock_fluid(name: &str) -> Result<&'static StockFluid, String> {
    STOCK_FLUIDS.iter().find(|f| f.name == name).ok_or_else(|| {
        let names: Vec<String> = STOCK_FLUIDS
            .iter()
            .map(|f| format!("\"{}\"", f.name))
            .collect();
        format!(
            "unknown fluid `{name}`; the predefined fluids are {}",
            names.join(", ")
        )
    })
}

/// Bulk modulus of a liquid with entrained gas, and its derivative in p
/// (Constant Volume Chamber page): with r = (p_a/(p_a + p))^(1/n),
/// E = E_l·(1 + α·r)/(1 + α·r·E_l/(n·(p_a + p))); p gauge, n in [1, 2).
/// With no gas (α = 0) the law is E = E_l at every pressure, below −p_a
/// too, where r itself is undefined.
pub fn mixture_bulk_modulus(e_l: f64, alpha: f64, p: f64, n: f64) -> (f64, f64) {
    if alpha == 0.0 {
        return (e_l, 0.0);
    }
    let pabs = P_ATM + p;
    let r = (P_ATM / pabs).powf(1.0 / n);
    let dr = -r / (n * pabs);
    let num = e_l * (1.0 + alpha * r);
    let den = 1.0 + alpha * r * e_l / (n * pabs);
    let dnum = e_l * alpha * dr;
    let dden = alpha * e_l / n * (dr / pabs - r / (pabs * pabs));
    (num / den, (dnum * den - num * dden) / (den * den))
}

/// Atmospheric pressure used by the gas-mixture bulk modulus \[Pa\].
pub const P_ATM: f64 = 101_325.0;

/// Properties of the working fluid of one hydraulic loop (SI units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FluidProps {
    /// Density \[kg/m^3\].
    pub rho: f64,
    /// Kinematic viscosity \[m^2/s\].
    pub nu: f64,
    /// Bulk modulus of the pure liquid \[Pa\].
    pub beta: f64,
    /// Relative amount of entrained (nondissolved) gas, at atmospheric pressure \[1\].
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

#[cfg(test)]
mod tests {
    use super::{P_ATM, mixture_bulk_modulus};

    #[test]
    fn a_liquid_without_gas_keeps_its_modulus_below_vacuum() {
        for p in [-2.0 * P_ATM, -P_ATM, 0.0, 1e7] {
            assert_eq!(mixture_bulk_modulus(1.5e9, 0.0, p, 1.4), (1.5e9, 0.0));
        }
        // with gas at atmospheric gauge 0: r = 1, E = E_l(1 + α)/(1 + α E_l/(n p_a))
        let (e, _) = mixture_bulk_modulus(1.5e9, 0.005, 0.0, 1.4);
        let by_hand = 1.5e9 * 1.005 / (1.0 + 0.005 * 1.5e9 / (1.4 * P_ATM));
        assert!((e / by_hand - 1.0).abs() < 1e-14, "{e} vs {by_hand}");
    }
}
