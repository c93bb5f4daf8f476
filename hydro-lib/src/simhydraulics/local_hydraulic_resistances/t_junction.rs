//! T-junction (SimHydraulics/Local Hydraulic Resistances).
//!
//! ```text
//! A ──(main area, K_AB / K_BA)── B
//!  ╲                            ╱
//!   (branch, K_AA1 / K_A1A)  (branch, K_A1B / K_BA1)
//!            ╲            ╱
//!                  A1
//! ```
//! A composite of three Local Resistances in a triangle with no internal
//! node (errata; the diagram is lost): A–B with the main-pipe area, A–A1 and
//! A1–B with the branch-pipe area, each with its direct and reverse loss
//! coefficients. Parts: `name.ab`, `name.aa1`, `name.a1b`.

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

use super::LocalResistance;

component! {
    /// T-junction: three-way junction with direction-dependent losses.
    pub TJunction {
        nodes {
            /// Main pipe end A.
            A: Hydraulic,
            /// Main pipe end B.
            B: Hydraulic,
            /// Branch pipe end A1.
            A1: Hydraulic,
        }
        parameters {
            /// Main pipe diameter.
            d_main: 0.01 "m",
            /// Branch pipe diameter.
            d_branch: 0.01 "m",
            /// A-B pressure loss coefficient.
            k_ab: 1.12,
            /// B-A pressure loss coefficient.
            k_ba: 1.12,
            /// A-A1 pressure loss coefficient.
            k_aa1: 1.36,
            /// A1-A pressure loss coefficient.
            k_a1a: 1.65,
            /// A1-B pressure loss coefficient.
            k_a1b: 1.6,
            /// B-A1 pressure loss coefficient.
            k_ba1: 1.8,
        }
        checks {
            d_main > 0.0;
            d_branch > 0.0;
        }
        components {
            ab: LocalResistance { area: PI * d_main^2 / 4.0, k_direct: k_ab, k_reverse: k_ba },
            aa1: LocalResistance { area: PI * d_branch^2 / 4.0, k_direct: k_aa1, k_reverse: k_a1a },
            a1b: LocalResistance { area: PI * d_branch^2 / 4.0, k_direct: k_a1b, k_reverse: k_ba1 },
        }
        connections {
            connect(A, ab.A);
            connect(A, aa1.A);
            connect(B, ab.B);
            connect(B, a1b.B);
            connect(A1, aa1.B);
            connect(A1, a1b.A);
        }
    }
}
