//! Translational Friction (Foundation/Mechanical/Translational Elements).
//!
//! ```text
//! |v| > v_th:  F = f·v + sign(v)·(F_C + (F_brk − F_C)·exp(−c_v·|v|))
//! |v| ≤ v_th:  F = v·F(v_th)/v_th,   F(v_th) = f·v_th + F_C + (F_brk − F_C)·exp(−c_v·v_th)
//! v = v_R − v_C
//! ```
//! Interpretation (errata): the linear-region slope is the printed
//! equation's (continuous at v_th), not the text's F_brk/v_th. Checks
//! 0 < F_C ≤ F_brk, f ≥ 0, c_v > 0, v_th > 0. The switch is an event.

use crate::foundation::domains::Translational;
use crate::foundation::mechanical::templates::{TranslationalFlanges, friction};

friction!(
    doc: "Translational Friction: Coulomb, breakaway (Stribeck) and viscous friction.",
    name: TranslationalFriction,
    flanges: TranslationalFlanges,
    across: v,
    through: f,
    effort_unit: "N",
    speed_unit: "m/s",
    breakaway: 25.0,
    coulomb: 20.0,
    viscous: 100.0,
    viscous_unit: "N/(m/s)",
    cv: 10.0,
    cv_unit: "s/m",
    v_th: 1e-4
);
