//! Fixed Orifice (Foundation/Hydraulic/Hydraulic Elements).
//!
//! ```text
//! q = C_D·A·√(2/ρ·|p|)·sign(p)       for |p| ≥ p_cr   (turbulent)
//! q = 2·C_DL·A·D_H/(ν·ρ)·p            for |p| < p_cr   (laminar)
//! p = p_A − p_B,  C_DL = (C_D/√Re_cr)²,  D_H = √(4A/π),  p_cr = ρ/2·(Re_cr·ν/(C_D·D_H))²
//! ```
//! Positive direction A → B. Interpretation (errata §0): the manual tests
//! the regime on Re = q·D_H/(A·ν) with the signed, unknown q; the intended
//! test is on the pressure drop against p_cr, which is |Re| ≥ Re_cr on the
//! turbulent branch and keeps q continuous. The transition stays sharp, as
//! the manual assumes; both laws meet at ±p_cr, so the switch is followed
//! from the state without a zero crossing (`no_event`). The law is the
//! DSL's shared `orifice_flow`. Fluid inertia is not taken into account.
//! See also: Variable Orifice, Annular Orifice.

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

use crate::foundation::hydraulic::laws::orifice_flow;

use super::partials::{FlowPath, OrificeCoefficients};

component! {
    /// Fixed Orifice: hydraulic orifice with constant cross-sectional area.
    pub FixedOrifice extends FlowPath, OrificeCoefficients {
        parameters {
            /// Orifice area.
            area: 1e-4 "m^2",
        }
        checks {
            area > 0.0;
        }
        equations {
            q == orifice_flow(area, A.p - B.p, cd, re_cr);
        }
    }
}
