//! Segmented Pipeline (SimHydraulics/Pipelines).
//!
//! A chain of N segments, after the errata (figures lost):
//! ```text
//! A ─R₀─ n₀ ─I₀─ N₁ ─I₁─ nn₁ ─R₁─ N₂ ─I₂─ nn₂ ─R₂─ … N_N ─I_N─ nn_N ─R_N─ B
//!                │                 │                    │
//!               C₁                C₂                   C_N
//! ```
//! N + 1 Resistive Tubes (circular, d, length L/(N+1), equivalent length
//! L_eq/(N+1)), N + 1 Fluid Inertias (area π·d²/4, length L/(N+1)) and N
//! Constant Volume Chambers (d, length L/N, the wall model). The manual's
//! "Pipe cross section type" is a copy error: the block is circular only.
//! The manual's rule for N: N > 4L·ω/(π·c) for the highest frequency ω of
//! interest (c the speed of sound). The manual sets no upper bound; hydro
//! refuses N above 100,000 (600,000 unknowns), where a run no longer fits
//! memory and time, instead of expanding without end.
//!
//! Parts are arrays whose length is the parameter N (`tube[0..=N]`,
//! `inertia[0..=N]`, `chamber[1..=N]`), named `name.tube0`, `name.inertia0`,
//! `name.chamber1`, … in the results.
//!
//! Simulating many segments (measured; docs/solver-experiments.md, "Long lines"):
//! the line's highest modes, at about 2c·N/L, are lightly damped (the
//! laminar damping rate 32ν/d² does not grow with N). With trapped air a
//! pressure front steepens to one segment's width and rings at those
//! modes, so the steps grow with N. Without trapped air, at hundreds of
//! segments, BDF orders 3 to 5 can amplify those modes at some step
//! sizes; `max_order = 2` (orders 1-2 are A-stable) then gives the more
//! accurate run in fewer steps (400 segments between a 0 → 2 MPa sine and
//! an orifice, rtol 1e-4: 3,077 steps and 7e-4 of a signal's range off a
//! reference at 1e-7, against 9,360 steps and 6.3e-3 at the default
//! order 5).

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

use crate::foundation::hydraulic::elements::TubeFriction;

use crate::foundation::hydraulic::elements::{ConstantVolumeChamber, FluidInertia, ResistiveTube};

component! {
    /// Segmented Pipeline: friction, inertia and compressibility in N segments.
    pub SegmentedPipeline extends TubeFriction {
        nodes {
            /// Pipe inlet.
            A: Hydraulic,
            /// Pipe outlet.
            B: Hydraulic,
        }
        parameters {
            /// Number of segments N.
            segments: int 1,
            /// Pipe wall type.
            wall: "Rigid" in ["Rigid", "Compliant"],
            /// Static pressure-diameter coefficient.
            kp: 2e-10 "m/Pa",
            /// Viscoelastic process time constant.
            tau: 0.008 "s",
            /// Specific heat ratio.
            n: 1.4,
        }
        checks {
            segments >= 1;
            segments <= 100000;
        }
        components {
            tube[k in 0..=segments]: ResistiveTube {
                length: length / (segments + 1.0),
                length_eq: length_eq / (segments + 1.0),
                ..TubeFriction,
            },
            inertia[k in 0..=segments]: FluidInertia {
                area: PI * diameter ^ 2.0 / 4.0,
                length: length / (segments + 1.0),
            },
            chamber[k in 1..=segments]: ConstantVolumeChamber {
                spec: "By length and diameter",
                wall: wall,
                d0: diameter,
                length: length / segments,
                kp: kp,
                tau: tau,
                n: n,
            },
        }
        connections {
            // A ─R₀─ n₀ ─I₀─ N₁ (C₁) ─I₁─ nn₁ ─R₁─ N₂ (C₂) … N_N ─I_N─ nn_N ─R_N─ B
            connect(A, tube[0].A);
            connect(tube[0].B, inertia[0].A);
            connect(inertia[0].B, inertia[1].A);
            for k in 2..=segments {
                connect(tube[k - 1].B, inertia[k].A);
            }
            for k in 1..=segments {
                connect(chamber[k].A, inertia[k].A);
                connect(inertia[k].B, tube[k].A);
            }
            connect(B, tube[segments].B);
        }
    }
}
