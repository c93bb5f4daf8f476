//! Constant Volume Chamber (Foundation/Hydraulic/Hydraulic Elements).
//!
//! ```text
//! q = (V_c/E)·dp/dt                                   rigid walls
//! q = (V_c/E)·dp/dt + (π·d·L/2)·(1 + p/E)·dΔd/dt      compliant walls
//! τ·dΔd/dt + Δd = K_p·p,   d = d₀ + Δd,   V_c = π·d²·L/4 (or the given volume)
//! E = E_l·(1 + α·r)/(1 + α·r·E_l/(n·(p_a + p))),   r = (p_a/(p_a + p))^(1/n)
//! ```
//! The port's flow is positive into the chamber. Interpretations, after the
//! errata: E is the tangent modulus (q has no d(1/E)/dt term); the lag acts
//! on the diameter increment Δd; p_a = 101325 Pa is internal; wall
//! compliance applies only "By length and diameter" (a chamber "By volume"
//! is rigid); the hidden initial pressure `p0` (default 0) is a high-priority
//! start value. E_l and α are the loop's fluid bulk modulus and gas ratio, so
//! α = 0 gives the pure-liquid regimes. The mixture formula
//! `α·p_a^(1/n)/(n·(p_a+p)^((n+1)/n))` is written as `α·r/(n·(p_a+p))`, the
//! same quantity (the DSL's `mixture_bulk_modulus`). No guard below p = −p_a (errata: proposed, not adopted).
//! See also: Variable Volume Chamber.

use crate::foundation::domains::Hydraulic;
use hydro_macros::component;

use crate::foundation::hydraulic::laws::mixture_bulk_modulus;

component! {
    /// Constant Volume Chamber: hydraulic capacity of constant volume.
    pub ConstantVolumeChamber {
        nodes {
            /// Chamber inlet.
            A: Hydraulic,
        }
        parameters {
            /// Chamber specification.
            spec: "By volume" in ["By volume", "By length and diameter"],
            /// Chamber wall type.
            wall: "Rigid" in ["Rigid", "Compliant"],
            /// Chamber volume.
            volume: 1e-4 "m^3",
            /// Chamber internal diameter.
            d0: 0.01 "m",
            /// Cylindrical chamber length.
            length: 1.0 "m",
            /// Static pressure-diameter coefficient.
            kp: 1.2e-12 "m/Pa",
            /// Viscoelastic process time constant.
            tau: 0.01 "s",
            /// Specific heat ratio.
            n: 1.4,
            /// Initial pressure (hidden in the manual's dialog).
            p0: 0.0 "Pa",
        }
        checks {
            volume > 0.0;
            d0 > 0.0;
            length > 0.0;
            kp >= 0.0;
            tau > 0.0;
            n >= 1.0 && n < 2.0;
        }
        fluid { beta, alpha }
        variables {
            /// Flow rate into the chamber.
            q: 0.0 "m^3/s",
            /// Gauge pressure in the chamber.
            p: p0 "Pa" high,
            /// Diameter increment of a compliant wall.
            dd: 0.0 "m",
        }
        branches { q: A.q -> *; }
        intermediates {
            e = mixture_bulk_modulus(p, n);
            d = d0 + dd;
            vc = if spec == "By volume" { volume } else { PI * d^2 / 4.0 * length };
        }
        equations {
            p == A.p;
            if spec == "By length and diameter" && wall == "Compliant" {
                tau * der(dd) + dd == kp * p;
                q == vc / e * der(p) + PI * d * length / 2.0 * (1.0 + p / e) * der(dd);
            } else {
                dd == 0.0;
                q == vc / e * der(p);
            }
        }
    }
}
