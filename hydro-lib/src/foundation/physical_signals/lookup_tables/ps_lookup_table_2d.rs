//! PS Lookup Table (2D) (Foundation/Physical Signals/Lookup Tables).
//!
//! ```text
//! z = f(x, y) over the grid xᵢ × yⱼ (table zᵢⱼ: rows along x, columns along y)
//! ```
//! Linear is bilinear; Cubic and Spline are the tensor products of PCHIP and
//! of the not-a-knot spline. The manual states no defaults (dialog lost):
//! x = y = [1, 2, 3] and z = x·y are chosen here. Ports unlabeled: inputs
//! `I1` (x), `I2` (y), output `O`.

use hydro_macros::component;

component! {
    /// PS Lookup Table (2D): output as a tabulated function of two inputs.
    pub PsLookupTable2d {
        inputs {
            /// Input x.
            I1,
            /// Input y.
            I2,
        }
        outputs {
            /// Output z.
            O,
        }
        parameters {
            /// Vector of input values along X-axis.
            x: [1.0, 2.0, 3.0],
            /// Vector of input values along Y-axis.
            y: [1.0, 2.0, 3.0],
            /// Tabulated function values (rows along x, columns along y).
            z: [[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [3.0, 6.0, 9.0]],
            /// Interpolation method.
            method: "Linear" in ["Linear", "Cubic", "Spline"],
            /// Extrapolation method.
            extrapolation: "From last 2 points" in ["From last 2 points", "From last point"],
        }
        checks {
            increasing(x);
            increasing(y);
            rows(z) == len(x);
            cols(z) == len(y);
        }
        equations {
            O == interp2(x, y, z, I1, I2, method, extrapolation);
        }
    }
}
