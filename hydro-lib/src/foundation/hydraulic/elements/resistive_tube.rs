//! Resistive Tube (Foundation/Hydraulic/Hydraulic Elements).
//!
//! ```text
//! Re ≤ Re_L:         p = s·ν·ρ·L_eff·q / (2·D_H²·A)                      (laminar, f = s/Re)
//! Re_L < Re < Re_T:  p = f·L_eff/D_H·ρ/(2A²)·q·|q|,  f = f_L + (f_T − f_L)·(Re − Re_L)/(Re_T − Re_L)
//! Re ≥ Re_T:         p = f·L_eff/D_H·ρ/(2A²)·q·|q|,  f = [−1.8·log10(6.9/Re + (r/(3.7·D_H))^1.11)]^−2
//! Re = |q|·D_H/(A·ν),  L_eff = L + L_eq,  f_L = s/Re_L,  f_T = the Haaland value at Re_T
//! ```
//! Interpretations (errata): Re uses |q|; the laminar law is written
//! linearly (no s/Re singularity at q = 0); the friction factors the manual
//! only names are Haaland's; p is continuous at Re_L and Re_T. The errata
//! list these hard switches as events; since both sides agree on them they
//! are `no_event` conditions here: the switch stays sharp, but the solver
//! takes it where the state is, with no zero crossing (ARCHITECTURE.md,
//! "Continuous switches without events": a line of tubes no longer stops
//! at every regime change, and its answer converges with the tolerance). Circular: A = π·d²/4, D_H = d; non-circular: the
//! given area and hydraulic diameter. Positive direction A → B.
//! See also: Linear Hydraulic Resistance, Hydraulic Pipeline.

use crate::foundation::domains::Hydraulic;
use hydro_macros::{component, partial};

use super::partials::FlowPath;

partial! {
    /// A circular pipe's friction parameters, which the Resistive Tube and
    /// the Hydraulic and Segmented Pipelines share: diameter, length, the
    /// equivalent length of local resistances, roughness and the margins
    /// of the laminar and turbulent regimes.
    pub(crate) TubeFriction {
        parameters {
            /// Internal diameter.
            diameter: 0.01 "m",
            /// Length.
            length: 5.0 "m",
            /// Aggregate equivalent length of local resistances.
            length_eq: 1.0 "m",
            /// Internal surface roughness height.
            roughness: 1.5e-5 "m",
            /// Laminar flow upper margin Re_L.
            re_l: 2000.0,
            /// Turbulent flow lower margin Re_T.
            re_t: 4000.0,
        }
        checks {
            diameter > 0.0;
            length > 0.0;
            length_eq >= 0.0;
            roughness >= 0.0;
            re_l > 0.0;
            re_t > re_l;
        }
    }
}

partial! {
    /// A non-circular cross section, given by its area, hydraulic diameter
    /// and the shape factor of its laminar friction (the Resistive Tube's
    /// and the Hydraulic Pipeline's).
    pub(crate) NonCircularSection {
        parameters {
            /// Non-circular cross-sectional area.
            area_nc: 1e-4 "m^2",
            /// Non-circular hydraulic diameter.
            dh_nc: 0.0112 "m",
            /// Geometrical shape factor s.
            shape_factor: 64.0,
        }
        checks {
            area_nc > 0.0;
            dh_nc > 0.0;
            shape_factor > 0.0;
        }
    }
}

component! {
    /// Resistive Tube: hydraulic pipeline with friction losses.
    pub ResistiveTube extends FlowPath, TubeFriction, NonCircularSection {
        parameters {
            /// Tube cross section type.
            cross_section: "Circular" in ["Circular", "Non-circular"],
        }
        fluid { rho, nu }
        intermediates {
            area = if cross_section == "Circular" { PI * diameter^2 / 4.0 } else { area_nc };
            dh = if cross_section == "Circular" { diameter } else { dh_nc };
            leff = length + length_eq;
            re = abs(q) * dh / (area * nu);
            rel_rough = (roughness / (3.7 * dh))^1.11;
            f_l = shape_factor / re_l;
            f_t = (-1.8 * log10(6.9 / re_t + rel_rough))^(-2.0);
            f_mid = f_l + (f_t - f_l) * (re - re_l) / (re_t - re_l);
            f_turb = (-1.8 * log10(6.9 / re + rel_rough))^(-2.0);
            quad = leff / dh * rho / (2.0 * area^2) * q * abs(q);
        }
        equations {
            A.p - B.p == if no_event(re <= re_l) {
                shape_factor * nu * rho * leff * q / (2.0 * dh^2 * area)
            } else if no_event(re < re_t) {
                f_mid * quad
            } else {
                f_turb * quad
            };
        }
    }
}
