//! Fixed Orifice (Foundation/Hydraulic/Hydraulic Elements).
//!
//! ```text
//! q = C_D·A·√(2/ρ·|p|)·sign(p)       for |Re| ≥ Re_cr   (turbulent)
//! q = 2·C_DL·A·D_H/(ν·ρ)·p            for |Re| < Re_cr   (laminar)
//! p = p_A − p_B,  Re = q·D_H/(A·ν),  C_DL = (C_D/√Re_cr)²,  D_H = √(4A/π)
//! ```
//! Positive direction A → B. Interpretation: the manual prints `Re` without
//! `|q|`; the regime test uses |Re| (the catalog notes the garble). The
//! switch is a zero-crossing event on |Re| − Re_cr (sharp transition, as the
//! manual assumes). Fluid inertia is not taken into account.
//! See also: Variable Orifice, Annular Orifice.

use hydro_macros::component;

component! {
    /// Fixed Orifice: hydraulic orifice with constant cross-sectional area.
    pub FixedOrifice {
        nodes {
            /// Orifice inlet.
            A: hydraulic,
            /// Orifice outlet.
            B: hydraulic,
        }
        parameters {
            /// Orifice area.
            area: 1e-4 "m^2",
            /// Flow discharge coefficient.
            cd: 0.7,
            /// Critical Reynolds number.
            re_cr: 12.0,
        }
        checks {
            area > 0.0;
            cd > 0.0;
            re_cr > 0.0;
        }
        fluid { rho, nu }
        variables {
            /// Flow rate from A to B.
            q: 0.0 "m^3/s",
        }
        branches { q: A.q -> B.q; }
        intermediates {
            p = A.p - B.p;
            dh = sqrt(4.0 * area / PI);
            re = q * dh / (area * nu);
            cdl = (cd / sqrt(re_cr))^2;
        }
        equations {
            if abs(re) >= re_cr {
                q == cd * area * sqrt(2.0 / rho * abs(p)) * sign(p);
            } else {
                q == 2.0 * cdl * area * dh / (nu * rho) * p;
            }
        }
    }
}
