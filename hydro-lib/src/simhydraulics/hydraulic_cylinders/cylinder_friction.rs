//! Cylinder Friction (SimHydraulics/Hydraulic Cylinders).
//!
//! ```text
//! F_C = F_pr + f_cfr·(max(p_A, 0) + max(p_B, 0))
//! |v| > v_th:  F = f_vfr·v + F_C·(1 + (K_brk − 1)·exp(−c_v·|v|))·sign(v)
//! |v| ≤ v_th:  F = K·v,   K = (F_C·(1 + (K_brk − 1)·exp(−c_v·v_th)) + f_vfr·v_th)/v_th
//! v = v_R − v_C
//! ```
//! Interpretation (errata): the Coulomb force grows with the positive gauge
//! pressures of both chambers (the manual prints p_A − p_B); A and B only
//! sense pressure (no flow). The switch |v| = v_th is an event; max() kinks
//! at zero pressure are not.

use crate::foundation::domains::{Hydraulic, Translational};
use hydro_macros::component;

component! {
    /// Cylinder Friction: seal friction of a hydraulic cylinder, pressure dependent.
    pub CylinderFriction {
        nodes {
            /// Chamber A pressure port.
            A: Hydraulic,
            /// Chamber B pressure port.
            B: Hydraulic,
            /// Rod port.
            R: Translational,
            /// Case port.
            C: Translational,
        }
        parameters {
            /// Preload force F_pr.
            preload: 10.0 "N",
            /// Coulomb friction force coefficient f_cfr.
            f_cfr: 1e-6 "N/Pa",
            /// Breakaway friction increase coefficient K_brk.
            k_brk: 1.0,
            /// Viscous friction coefficient f_vfr.
            viscous: 100.0 "N/(m/s)",
            /// Transition approximation coefficient c_v.
            cv: 10.0 "s/m",
            /// Linear region velocity threshold.
            v_th: 1e-4 "m/s",
        }
        checks {
            preload >= 0.0;
            f_cfr >= 0.0;
            k_brk >= 1.0;
            viscous >= 0.0;
            cv > 0.0;
            v_th > 0.0;
        }
        variables {
            /// Friction force from R to C.
            f: 0.0 "N",
            /// Flow drawn at A (zero).
            q_a: 0.0 "m^3/s",
            /// Flow drawn at B (zero).
            q_b: 0.0 "m^3/s",
        }
        branches {
            f: R.f -> C.f;
            q_a: A.q -> *;
            q_b: B.q -> *;
        }
        intermediates {
            v = R.v - C.v;
            fc = preload + f_cfr * (max(A.p, 0.0) + max(B.p, 0.0));
            k_lin = (fc * (1.0 + (k_brk - 1.0) * exp(-cv * v_th)) + viscous * v_th) / v_th;
        }
        equations {
            q_a == 0.0;
            q_b == 0.0;
            f == if abs(v) <= v_th {
                k_lin * v
            } else {
                viscous * v + fc * (1.0 + (k_brk - 1.0) * exp(-cv * abs(v))) * sign(v)
            };
        }
    }
}
