//! The closed-loop actuator demo: the servo settles on its reference, the
//! piston's forces balance at rest, and the pressure-compensated pump holds
//! its outlet in its regulation range with the flow its law gives by hand.

mod common;
#[allow(dead_code)]
#[path = "../examples/closed_loop_actuator.rs"]
mod demo;

use common::at;
use hydro::prelude::*;

#[test]
fn servo_settles_and_the_pump_regulates() {
    let r = demo::run(1.0).unwrap();
    // proportional control of an integrating plant: no steady-state error
    let x = at(&r, "position.P", 1.0);
    assert!((x - demo::REFERENCE).abs() < 1e-5, "{x}");
    // at rest with no load force: p_A·A_A = p_B·A_B (10 and 5 cm²)
    let (pa, pb) = (at(&r, "cylinder.A.p", 1.0), at(&r, "cylinder.B.p", 1.0));
    assert!((pa * 1e-3 - pb * 5e-4).abs() < 1.0, "{pa} vs {pb}");
    // the pump never passes p_set + p_reg = 10.6 MPa
    let p = r.get("pump.P.p").unwrap();
    assert!(p.iter().all(|v| *v <= 10.6e6 + 1e3));
    // at rest: D = D_max/p_reg·(p_set + p_reg − p), q = D·ω − k_leak·p
    let p_end = at(&r, "pump.P.p", 1.0);
    assert!(p_end > 10e6 && p_end < 10.6e6, "{p_end}");
    let nu = HydraulicFluid::default().properties().unwrap().nu;
    let k_leak = 5e-6 * 188.0 * (1.0 - 0.85) * 18e-6 / (1e7 * nu);
    let d = 5e-6 / 6e5 * (10.6e6 - p_end);
    let q = at(&r, "pump.q", 1.0);
    let by_hand = d * demo::PUMP_SPEED - k_leak * p_end;
    assert!((q - by_hand).abs() < 1e-9, "{q} vs {by_hand}");
}
