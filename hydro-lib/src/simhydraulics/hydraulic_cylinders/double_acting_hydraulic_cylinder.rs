//! Double-Acting Hydraulic Cylinder (SimHydraulics/Hydraulic Cylinders).
//!
//! A composite, wired as the errata give (the schematic is lost):
//! ```text
//! A ─┬─ conv_a (area A_A, orientation +c) ── R, C
//!    └─ chamber_a (A_A, "Increases at positive", V_deadA + A_A·x₀)
//! B ─┬─ conv_b (area A_B, orientation −c) ── R, C
//!    └─ chamber_b (A_B, "Decreases at positive", V_deadB + A_B·(s − x₀))
//! R, C ── stop (bounds s − x₀ / −x₀ for c = +1, x₀ / x₀ − s for c = −1)
//! R, C ── sensor (offset 0) ─P─▶ gain c ─▶ chamber_a.P, chamber_b.P
//! ```
//! c = +1 for "Acts in positive direction". One contact stiffness and
//! damping serve both caps. Parts are named `name.conv_a`, `name.chamber_a`,
//! `name.conv_b`, `name.chamber_b`, `name.stop`, `name.sensor`, `name.gain`.

use crate::foundation::domains::{Hydraulic, Translational};
use hydro_macros::component;

use super::cylinder_frame::CylinderFrame;
use crate::foundation::hydraulic::elements::{
    TranslationalHydroMechanicalConverter, VariableVolumeChamber,
};

component! {
    /// Double-Acting Hydraulic Cylinder: two chambers acting on one piston.
    pub DoubleActingHydraulicCylinder extends CylinderFrame {
        nodes {
            /// Chamber A port.
            A: Hydraulic,
            /// Chamber B port.
            B: Hydraulic,
        }
        parameters {
            /// Chamber A piston area.
            area_a: 0.001 "m^2",
            /// Chamber B piston area.
            area_b: 5e-5 "m^2",
            /// Dead volume A.
            dead_volume_a: 1e-4 "m^3",
            /// Dead volume B.
            dead_volume_b: 1e-4 "m^3",
        }
        checks {
            area_a > 0.0;
            area_b > 0.0;
            dead_volume_a > 0.0;
            dead_volume_b > 0.0;
        }
        components {
            conv_a: TranslationalHydroMechanicalConverter { area: area_a, orientation: orientation },
            conv_b: TranslationalHydroMechanicalConverter {
                area: area_b,
                orientation: if orientation == "Acts in positive direction" { "Acts in negative direction" } else { "Acts in positive direction" },
            },
            chamber_a: VariableVolumeChamber {
                area: area_a,
                orientation: "Increases at positive",
                dead_volume: dead_volume_a + area_a * x0,
                n: n,
            },
            chamber_b: VariableVolumeChamber {
                area: area_b,
                orientation: "Decreases at positive",
                dead_volume: dead_volume_b + area_b * (stroke - x0),
                n: n,
            },
        }
        connections {
            connect(A, conv_a.A);
            connect(A, chamber_a.A);
            connect(B, conv_b.A);
            connect(B, chamber_b.A);
            connect(R, conv_a.R);
            connect(R, conv_b.R);
            connect(C, conv_a.C);
            connect(C, conv_b.C);
            connect(gain.O, chamber_a.P);
            connect(gain.O, chamber_b.P);
        }
    }
}
