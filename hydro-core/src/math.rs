//! Scalar functions that generated code calls.

/// sign(x): 1, -1, or 0 at 0 (as the manual's `sign`).
pub fn sign(x: f64) -> f64 {
    // NaN stays NaN, so a failed evaluation is seen by the solver
    if x == 0.0 { 0.0 } else { x.signum() }
}
