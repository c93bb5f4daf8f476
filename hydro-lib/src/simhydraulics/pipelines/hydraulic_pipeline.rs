//! Hydraulic Pipeline (SimHydraulics/Pipelines).
//!
//! A composite, after the errata (the schematic is lost): a T-network
//! ```text
//! A ─[Resistive Tube, L/2, L_eq/2]─ n ─[Resistive Tube, L/2, L_eq/2]─ B
//!                                   │
//!                      Constant Volume Chamber (length L, diameter d)
//! ```
//! The tubes take the cross section, diameter, non-circular area and
//! hydraulic diameter, shape factor, roughness and Reynolds margins; the
//! chamber the wall type ("Flexible" is the chamber's "Compliant"), the
//! pressure-diameter coefficient, time constant and specific heat ratio.
//! Non-circular pipes: the chamber volume is A_nc·L with rigid walls (errata:
//! proposed, unverified; our choice — the source always sizes it with d).
//! Defaults as the manual (K_p = 2e-10 m/Pa, τ = 0.008 s). Parts:
//! `name.tube_a`, `name.tube_b`, `name.chamber`.

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

use crate::foundation::hydraulic::elements::{NonCircularSection, TubeFriction};

use crate::foundation::hydraulic::elements::{ConstantVolumeChamber, ResistiveTube};

component! {
    /// Hydraulic Pipeline: friction losses and fluid compressibility of a pipe.
    pub HydraulicPipeline extends TubeFriction, NonCircularSection {
        nodes {
            /// Pipe inlet.
            A: Hydraulic,
            /// Pipe outlet.
            B: Hydraulic,
        }
        parameters {
            /// Pipe cross section type.
            cross_section: "Circular" in ["Circular", "Noncircular"],
            /// Pipe wall type.
            wall: "Rigid" in ["Rigid", "Flexible"],
            /// Static pressure-diameter coefficient.
            kp: 2e-10 "m/Pa",
            /// Viscoelastic process time constant.
            tau: 0.008 "s",
            /// Specific heat ratio.
            n: 1.4,
        }
        components {
            tube_a: ResistiveTube {
                cross_section: if cross_section == "Circular" { "Circular" } else { "Non-circular" },
                length: length / 2.0,
                length_eq: length_eq / 2.0,
                ..TubeFriction,
                ..NonCircularSection,
            },
            tube_b: ResistiveTube {
                cross_section: if cross_section == "Circular" { "Circular" } else { "Non-circular" },
                length: length / 2.0,
                length_eq: length_eq / 2.0,
                ..TubeFriction,
                ..NonCircularSection,
            },
            chamber: ConstantVolumeChamber {
                spec: if cross_section == "Circular" { "By length and diameter" } else { "By volume" },
                wall: if cross_section == "Circular" && wall == "Flexible" { "Compliant" } else { "Rigid" },
                volume: area_nc * length,
                d0: diameter,
                length: length,
                kp: kp,
                tau: tau,
                n: n,
            },
        }
        connections {
            connect(A, tube_a.A);
            connect(tube_a.B, tube_b.A);
            connect(tube_a.B, chamber.A);
            connect(B, tube_b.B);
        }
    }
}
