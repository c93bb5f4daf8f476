//! What the Single- and Double-Acting Hydraulic Cylinders share (errata:
//! their wiring): the rod and case ports, the stroke, initial position,
//! contact and orientation parameters, and the parts that do not depend on
//! the chambers: the hard stop at both caps (bounds s − x₀ / −x₀ for c =
//! +1, x₀ / x₀ − s for c = −1, one stiffness and damping for both), the
//! motion sensor of the rod against the case (offset 0) and the gain c
//! that turns its displacement into the chambers' piston position.

use hydro_macros::partial;

partial! {
    /// The cylinders' rod, case, stop and position sensing.
    pub(crate) CylinderFrame {
        nodes {
            /// Rod port.
            R: Translational,
            /// Case port.
            C: Translational,
        }
        parameters {
            /// Piston stroke.
            stroke: 0.1 "m",
            /// Piston initial position (from the cap).
            x0: 0.0 "m",
            /// Specific heat ratio.
            n: 1.4,
            /// Contact stiffness.
            k: 1e6 "N/m",
            /// Contact damping.
            d: 150.0 "N*s/m",
            /// Cylinder orientation.
            orientation: "Acts in positive direction" in ["Acts in positive direction", "Acts in negative direction"],
        }
        checks {
            stroke > 0.0;
            x0 >= 0.0 && x0 <= stroke;
        }
        components {
            stop: crate::foundation::mechanical::translational_elements::TranslationalHardStop {
                upper: if orientation == "Acts in positive direction" { stroke - x0 } else { x0 },
                lower: if orientation == "Acts in positive direction" { -x0 } else { x0 - stroke },
                k_upper: k,
                k_lower: k,
                d_upper: d,
                d_lower: d,
            },
            sensor: crate::foundation::mechanical::sensors_and_sources::IdealTranslationalMotionSensor { x0: 0.0 },
            gain: crate::foundation::physical_signals::functions::PsGain { gain: if orientation == "Acts in positive direction" { 1.0 } else { -1.0 } },
        }
        connections {
            connect(R, stop.R);
            connect(R, sensor.R);
            connect(C, stop.C);
            connect(C, sensor.C);
            connect(sensor.P, gain.I);
        }
    }
}
