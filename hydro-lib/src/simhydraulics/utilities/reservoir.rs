//! Reservoir (SimHydraulics/Hydraulic Utilities).
//!
//! ```text
//! p_P = p_level                                        (the tank pressure at the pump line)
//! q_R = orifice law R → tank on p_R − p_P: A_r = π·d_r²/4, D_H = d_r, Re_cr = 15, C_D = 1/√K
//! dV/dt = q_P + q_R,   V(0) = initial volume,   output V
//! ```
//! The manual prints no equations; after the errata: the pump line P sits
//! at the pressurization level (an ideal pressure source to the tank), the
//! return line R enters through an orifice; flows into the reservoir at P
//! and R fill it. The discharge coefficient is 1/√K so that the turbulent
//! loss is Δp = K·ρ·q|q|/(2A²) (errata: proposed, unverified; our choice;
//! the source's √K inverts K, identical at the default K = 1).

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

use crate::foundation::hydraulic::laws::orifice_flow;

component! {
    /// Reservoir: pressurized tank with a pump line and a return line.
    pub Reservoir {
        nodes {
            /// Pump (suction) line.
            P: Hydraulic,
            /// Return line.
            R: Hydraulic,
        }
        outputs {
            /// Fluid volume in the reservoir.
            V: "m^3",
        }
        parameters {
            /// Pressurization level (gauge).
            p_level: 0.0 "Pa",
            /// Initial fluid volume.
            v0: 0.02 "m^3",
            /// Return line diameter.
            d_return: 0.02 "m",
            /// Pressure loss coefficient in return line K.
            k_return: 1.0,
        }
        checks {
            v0 >= 0.0;
            d_return > 0.0;
            k_return > 0.0;
        }
        variables {
            /// Flow rate into the reservoir at P.
            q_p: 0.0 "m^3/s",
            /// Flow rate into the reservoir at R.
            q_r: 0.0 "m^3/s",
            /// Fluid volume (the state).
            V: v0 "m^3" high,
        }
        branches {
            q_p: P.q -> *;
            q_r: R.q -> *;
        }
        equations {
            P.p == p_level;
            q_r == orifice_flow(PI * d_return^2 / 4.0, R.p - P.p, 1.0 / sqrt(k_return), 15.0, d_return);
            der(V) == q_p + q_r;
        }
    }
}
