//! What the PS Dead Zone and PS Saturation share: one input, one output
//! and the two limits of the input's range, the upper at least the lower.

use hydro_macros::partial;

partial! {
    /// A signal operator on the range [lower, upper] of its input.
    pub(crate) SignalLimits {
        inputs {
            /// Input u.
            I,
        }
        outputs {
            /// Output y.
            O,
        }
        parameters {
            /// Upper limit.
            upper: 0.5,
            /// Lower limit.
            lower: -0.5,
        }
        checks { upper >= lower; }
    }
}
