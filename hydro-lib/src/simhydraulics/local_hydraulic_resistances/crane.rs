//! Crane TP-410M loss data the manual cites without printing (project data
//! `loss_coefficients.json`): the friction factor f_T of clean commercial
//! steel pipe against diameter (p. A-26), the miter-bend multipliers and the
//! 90° bend multipliers against r/d (p. A-29), and the angle correction
//! K_corr(α) = α·(0.0142 − 3.703e-5·α) (α in degrees, as printed).
//! Interpolation is piecewise linear, clamped outside the tables (proposed,
//! unverified: our choice, as the data file says).

use hydro_core::table::{Curve, Extrapolation, Method};

const DIAMETER_MM: [f64; 15] = [
    5.0, 10.0, 15.0, 20.0, 25.0, 32.0, 40.0, 50.0, 72.5, 100.0, 125.0, 150.0, 225.0, 350.0, 609.5,
];
const F_T: [f64; 15] = [
    0.035, 0.029, 0.027, 0.025, 0.023, 0.022, 0.021, 0.019, 0.018, 0.017, 0.016, 0.015, 0.014,
    0.013, 0.012,
];
const MITER_DEG: [f64; 7] = [0.0, 15.0, 30.0, 45.0, 60.0, 75.0, 90.0];
const MITER_K_OVER_FT: [f64; 7] = [2.0, 4.0, 8.0, 15.0, 25.0, 40.0, 60.0];
const BEND_R_OVER_D: [f64; 12] = [
    1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 20.0,
];
const BEND_K_OVER_FT: [f64; 12] = [
    20.0, 14.0, 12.0, 12.0, 14.0, 17.0, 24.0, 30.0, 34.0, 38.0, 42.0, 50.0,
];

fn linear(x: &[f64], y: &[f64], at: f64) -> f64 {
    Curve::new(x, y, Method::Linear, Extrapolation::FromLastPoint)
        .map_or(f64::NAN, |c| c.eval(at, 0))
}

/// f_T at pipe diameter `d` [m].
pub fn friction_factor(d: f64) -> f64 {
    linear(&DIAMETER_MM, &F_T, d * 1e3)
}

/// K_corr at angle `alpha` [rad].
pub fn angle_correction(alpha: f64) -> f64 {
    let deg = alpha.to_degrees();
    deg * (0.0142 - 3.703e-5 * deg)
}

/// Elbow loss coefficient: smooth 30·f_T·K_corr(α), or miter m(α)·f_T.
pub fn elbow_k(d: f64, alpha: f64, elbow_type: &str) -> f64 {
    if elbow_type == "Miter bend" {
        linear(&MITER_DEG, &MITER_K_OVER_FT, alpha.to_degrees()) * friction_factor(d)
    } else {
        30.0 * friction_factor(d) * angle_correction(alpha)
    }
}

/// Pipe bend curvature loss coefficient f_T(d)·n(r/d)·K_corr(α).
pub fn bend_k(d: f64, r: f64, alpha: f64) -> f64 {
    friction_factor(d) * linear(&BEND_R_OVER_D, &BEND_K_OVER_FT, r / d) * angle_correction(alpha)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn worked_defaults_of_the_data_file() {
        // smooth 90° elbow, d = 0.01 m: K ≈ 0.8509; bend d = 0.01, r = 0.04, 90°: K ≈ 0.3971
        let right = std::f64::consts::FRAC_PI_2;
        assert!((elbow_k(0.01, right, "Smoothly curved elbow") - 0.8509).abs() < 1e-4);
        assert!((bend_k(0.01, 0.04, right) - 0.3971).abs() < 1e-4);
        assert!((angle_correction(right) - 0.978057).abs() < 1e-6);
        assert!((elbow_k(0.01, right, "Miter bend") - 60.0 * 0.029).abs() < 1e-12);
        assert!(
            (friction_factor(0.0125) - 0.028).abs() < 1e-12,
            "linear between 10 and 15 mm"
        );
        assert_eq!(friction_factor(1.0), 0.012, "clamped beyond the table");
    }
}
