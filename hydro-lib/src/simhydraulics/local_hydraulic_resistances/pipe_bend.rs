//! Pipe Bend (SimHydraulics/Local Hydraulic Resistances).
//!
//! ```text
//! curvature:  K = f_T(d)·n(r/d)·K_corr(α)      (Crane TP-410M 90° bend multipliers n)
//! friction:   a Resistive Tube of diameter d, the bend's roughness and length r·α
//! ```
//! Interpretations (errata): the 90° bend multipliers are Crane's; the
//! combination is multiplicative; the straight-pipe friction is a Resistive
//! Tube of the arc length (Re_L 2000, Re_T 4000, no equivalent length) in
//! series with the curvature loss (proposed, unverified: our choice).
//! Parts: `name.tube` (A side) and `name.bend` (B side).

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

use super::LocalResistance;
use super::crane::bend_k;
use crate::foundation::hydraulic::elements::ResistiveTube;

component! {
    /// Pipe Bend: pressure loss of a curved pipe.
    pub PipeBend {
        nodes {
            /// Bend inlet.
            A: Hydraulic,
            /// Bend outlet.
            B: Hydraulic,
        }
        parameters {
            /// Pipe diameter.
            diameter: 0.01 "m",
            /// Bend radius.
            radius: 0.04 "m",
            /// Bend angle α.
            angle: 90.0 "deg",
            /// Internal surface roughness height.
            roughness: 1.5e-5 "m",
        }
        checks {
            diameter > 0.0;
            radius >= diameter && radius <= 20.0 * diameter;
            angle > 0.0 && angle <= PI;
            roughness >= 0.0;
        }
        components {
            tube: ResistiveTube {
                diameter: diameter,
                length: radius * angle,
                length_eq: 0.0,
                roughness: roughness,
            },
            bend: LocalResistance {
                area: PI * diameter^2 / 4.0,
                k_direct: bend_k(diameter, radius, angle),
                k_reverse: bend_k(diameter, radius, angle),
            },
        }
        connections {
            connect(A, tube.A);
            connect(tube.B, bend.A);
            connect(B, bend.B);
        }
    }
}
