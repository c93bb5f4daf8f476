//! Lever (Foundation/Mechanical/Mechanisms).
//!
//! ```text
//! v_C = K_AC·v_A + K_BC·v_B,   f_A = −K_AC·f_C,   f_B = −K_BC·f_C
//! K_AC = l_BC/(l_AC + l_BC),   K_BC = l_AC/(l_AC + l_BC)
//! ```
//! Interpretation (errata): the manual's F_A = K_AC·F_C, F_B = K_BC·F_C are
//! magnitudes; with forces entering the block at each port the signs follow
//! from the power balance f_A·v_A + f_B·v_B + f_C·v_C = 0. Displacements are
//! positive in the globally assigned positive direction.

use crate::foundation::domains::Translational;
use hydro_macros::component;

component! {
    /// Lever: ideal lever of two arms about the joint C.
    pub Lever {
        nodes {
            /// Arm end A.
            A: Translational,
            /// Arm end B.
            B: Translational,
            /// Joint C.
            C: Translational,
        }
        parameters {
            /// AC arm length.
            l_ac: 0.1 "m",
            /// BC arm length.
            l_bc: 0.1 "m",
        }
        checks {
            l_ac > 0.0;
            l_bc > 0.0;
        }
        variables {
            /// Force into the lever at A.
            f_a: 0.0 "N",
            /// Force into the lever at B.
            f_b: 0.0 "N",
            /// Force into the lever at C.
            f_c: 0.0 "N",
        }
        branches {
            f_a: A.f -> *;
            f_b: B.f -> *;
            f_c: C.f -> *;
        }
        intermediates {
            k_ac = l_bc / (l_ac + l_bc);
            k_bc = l_ac / (l_ac + l_bc);
        }
        equations {
            C.v == k_ac * A.v + k_bc * B.v;
            f_a == -k_ac * f_c;
            f_b == -k_bc * f_c;
        }
    }
}
