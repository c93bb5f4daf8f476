//! Rotational Friction (Foundation/Mechanical/Rotational Elements).
//!
//! ```text
//! |ω| > ω_th:  T = f·ω + sign(ω)·(T_C + (T_brk − T_C)·exp(−c_v·|ω|))
//! |ω| ≤ ω_th:  T = ω·T(ω_th)/ω_th
//! ω = ω_R − ω_C
//! ```
//! As the translational block (errata); the transition coefficient is in
//! s/rad (the manual prints rad/s).

use crate::foundation::mechanical::templates::friction;

friction!(
    "Rotational Friction: Coulomb, breakaway (Stribeck) and viscous friction in rotation.",
    RotationalFriction,
    rotational,
    w,
    t,
    "N*m",
    "rad/s",
    25.0,
    20.0,
    0.001,
    "N*m/(rad/s)",
    10.0,
    "s/rad",
    1e-4
);
