//! The pressure reducing valve demo: below the setting the valve is wide
//! open and the branch follows the supply; above it the branch is held in
//! the setting's band, where the valve's area law and the consumer's orifice
//! pass the same flow (both evaluated by hand).

mod common;
#[allow(dead_code)]
#[path = "../examples/power_unit_pressure_red_valve.rs"]
mod demo;

use common::at;
use hydro::prelude::*;

#[test]
fn branch_pressure_is_held_in_the_setting_band() {
    let r = demo::run(3.0).unwrap();
    let rho = HydraulicFluid::default().properties().unwrap().rho;
    // wide open at 1 MPa upstream: 1 cm² against the consumer's 2 mm²
    let (up, down) = (at(&r, "power_unit.P.p", 0.2), at(&r, "line.p", 0.2));
    assert!((down / up - 1.0).abs() < 1e-2, "{down} vs {up}");
    // regulating at 10 MPa upstream
    let (up, down) = (at(&r, "power_unit.P.p", 2.5), at(&r, "line.p", 2.5));
    assert!(down > demo::SETTING && down < demo::SETTING + 5e5, "{down}");
    let area = 1e-4 - (1e-4 - 1e-12) * (down - demo::SETTING) / 5e5;
    let q_valve = 0.7 * area * (2.0 * (up - down) / rho).sqrt();
    let q_consumer = 0.7 * demo::CONSUMER * (2.0 * down / rho).sqrt();
    let q = at(&r, "consumer.q", 2.5);
    assert!((q / q_consumer - 1.0).abs() < 1e-6, "{q} vs {q_consumer}");
    assert!((q / q_valve - 1.0).abs() < 1e-3, "{q} vs {q_valve}");
}
