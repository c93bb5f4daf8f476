//! Single-Acting Hydraulic Cylinder (SimHydraulics/Hydraulic Cylinders).
//!
//! A composite, as the manual describes it (its schematic is lost; wiring
//! after the errata):
//! ```text
//! A ─┬─ converter (area, orientation c) ── R, C
//!    └─ chamber (area, "Increases at positive", dead volume V_dead + A·x₀)
//! R, C ── hard stop (bounds s − x₀ / −x₀ for c = +1, x₀ / x₀ − s for c = −1)
//! R, C ── motion sensor (offset 0) ─P─▶ gain c ─▶ chamber.P
//!                                   └─▶ P (output)
//! ```
//! The output `P` (unlabeled in the manual) is the rod displacement
//! x_R − x_C measured from the initial position, neither offset by x₀ nor
//! multiplied by the orientation (errata). One contact stiffness and damping
//! serve both caps. The parts are named `name.converter`, `name.chamber`,
//! `name.stop`, `name.sensor`, `name.gain`.

use hydro_macros::component;

use crate::foundation::hydraulic::elements::{
    TranslationalHydroMechanicalConverter, VariableVolumeChamber,
};
use crate::foundation::mechanical::sensors_and_sources::IdealTranslationalMotionSensor;
use crate::foundation::mechanical::translational_elements::TranslationalHardStop;
use crate::foundation::physical_signals::functions::PsGain;

component! {
    /// Single-Acting Hydraulic Cylinder: converter, chamber, hard stop and position sensor.
    pub SingleActingHydraulicCylinder {
        nodes {
            /// Cylinder chamber port.
            A: hydraulic,
            /// Rod port.
            R: translational,
            /// Case port.
            C: translational,
        }
        outputs {
            /// Rod displacement from the initial position.
            P: "m",
        }
        parameters {
            /// Piston area.
            area: 0.001 "m^2",
            /// Piston stroke.
            stroke: 0.1 "m",
            /// Piston initial position (from the cap).
            x0: 0.0 "m",
            /// Dead volume.
            dead_volume: 1e-4 "m^3",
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
            area > 0.0;
            stroke > 0.0;
            x0 >= 0.0 && x0 <= stroke;
            dead_volume > 0.0;
        }
        components {
            converter: TranslationalHydroMechanicalConverter { area: area, orientation: orientation },
            chamber: VariableVolumeChamber {
                area: area,
                orientation: "Increases at positive",
                dead_volume: dead_volume + area * x0,
                n: n,
            },
            stop: TranslationalHardStop {
                upper: if orientation == "Acts in positive direction" { stroke - x0 } else { x0 },
                lower: if orientation == "Acts in positive direction" { -x0 } else { x0 - stroke },
                k_upper: k,
                k_lower: k,
                d_upper: d,
                d_lower: d,
            },
            sensor: IdealTranslationalMotionSensor { x0: 0.0 },
            gain: PsGain { gain: if orientation == "Acts in positive direction" { 1.0 } else { -1.0 } },
        }
        connections {
            connect(A, converter.A);
            connect(A, chamber.A);
            connect(R, converter.R);
            connect(R, stop.R);
            connect(R, sensor.R);
            connect(C, converter.C);
            connect(C, stop.C);
            connect(C, sensor.C);
            connect(sensor.P, gain.I);
            connect(gain.O, chamber.P);
            connect(P, sensor.P);
        }
    }
}
