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

use crate::foundation::domains::{Hydraulic, Translational};
use hydro_macros::component;

use super::cylinder_frame::CylinderFrame;
use crate::foundation::hydraulic::elements::{
    TranslationalHydroMechanicalConverter, VariableVolumeChamber,
};

component! {
    /// Single-Acting Hydraulic Cylinder: converter, chamber, hard stop and position sensor.
    pub SingleActingHydraulicCylinder extends CylinderFrame {
        nodes {
            /// Cylinder chamber port.
            A: Hydraulic,
        }
        outputs {
            /// Rod displacement from the initial position.
            P: "m",
        }
        parameters {
            /// Piston area.
            area: 0.001 "m^2",
            /// Dead volume.
            dead_volume: 1e-4 "m^3",
        }
        checks {
            area > 0.0;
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
        }
        connections {
            connect(A, converter.A);
            connect(A, chamber.A);
            connect(R, converter.R);
            connect(C, converter.C);
            connect(gain.O, chamber.P);
            connect(P, sensor.P);
        }
    }
}
