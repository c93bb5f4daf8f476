//! PS Lookup Table (1D) (Foundation/Physical Signals/Lookup Tables).
//!
//! ```text
//! y = f(u),  f interpolating (xᵢ, yᵢ): Linear, Cubic (PCHIP) or Spline;
//! outside: "From last 2 points" (linear from the end segment) or "From last point" (held)
//! ```
//! The manual gives no defaults for the vectors (its dialog image is lost):
//! x = [1, 2, 3, 4, 5], y = [1, 4, 9, 16, 25] are chosen here, with Linear
//! and From last 2 points. Breakpoint crossings are not events (the value is
//! continuous; the derivative jumps). Ports unlabeled: `I`, `O`.

use hydro_macros::component;

component! {
    /// PS Lookup Table (1D): output as a tabulated function of the input.
    pub PsLookupTable1d {
        inputs {
            /// Input u.
            I,
        }
        outputs {
            /// Output y.
            O,
        }
        parameters {
            /// Vector of input values (strictly increasing).
            x: [1.0, 2.0, 3.0, 4.0, 5.0],
            /// Vector of output values.
            y: [1.0, 4.0, 9.0, 16.0, 25.0],
            /// Interpolation method.
            method: "Linear" in ["Linear", "Cubic", "Spline"],
            /// Extrapolation method.
            extrapolation: "From last 2 points" in ["From last 2 points", "From last point"],
        }
        checks {
            increasing(x);
            len(x) == len(y);
        }
        equations {
            O == interp1(x, y, I, method, extrapolation);
        }
    }
}
