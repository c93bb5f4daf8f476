//! Rotational Friction (Foundation/Mechanical/Rotational Elements).
//!
//! ```text
//! |ω| > ω_th:  T = f·ω + sign(ω)·(T_C + (T_brk − T_C)·exp(−c_v·|ω|))
//! |ω| ≤ ω_th:  T = ω·T(ω_th)/ω_th
//! ω = ω_R − ω_C
//! ```
//! As the translational block (errata); the transition coefficient is in
//! s/rad (the manual prints rad/s).

use crate::foundation::domains::Rotational;
use crate::foundation::mechanical::templates::{RotationalFlanges, friction};

friction!(
    doc: "Rotational Friction: Coulomb, breakaway (Stribeck) and viscous friction in rotation.",
    name: RotationalFriction,
    flanges: RotationalFlanges,
    across: w,
    through: t,
    effort_unit: "N*m",
    speed_unit: "rad/s",
    breakaway: 25.0,
    coulomb: 20.0,
    viscous: 0.001,
    viscous_unit: "N*m/(rad/s)",
    cv: 10.0,
    cv_unit: "s/rad",
    v_th: 1e-4
);
