//! Scalar functions that generated code calls.

/// sign(x): 1, -1, or 0 at 0 (as the manual's `sign`).
pub fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}
