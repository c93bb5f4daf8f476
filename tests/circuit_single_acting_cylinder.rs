//! The single-acting cylinder circuit demo, against hand-evaluated values:
//! the actuator's motion profile, the valve's orifice law, the static
//! balance at the cylinder's stroke and the spring return.

mod common;
#[allow(dead_code)]
#[path = "../examples/circuit_single_acting_cylinder.rs"]
mod demo;

use common::at;

use hydro::prelude::*;

#[test]
fn cylinder_extends_to_its_stroke_and_returns() {
    let r = demo::run(4.4).unwrap();
    // actuator: switched on at 0.5 s; halfway through t_on = 0.1 s the
    // profile has covered ⅓·(3·½ − 1)² = 1/12 of the 10 mm stroke
    assert_eq!(at(&r, "actuator.O", 0.5), 0.0);
    let half = at(&r, "actuator.O", 0.55);
    assert!((half - 0.01 / 12.0).abs() < 1e-9, "{half}");
    // at 0.6 s, the profile's end and an event, the output is the last
    // step's interpolant before the event (1.2e-12 off with the circuits'
    // order rise, which interpolates there at order 4); from the event on
    // the stroke is held exactly
    let end = at(&r, "actuator.O", 0.6);
    assert!((end - 0.01).abs() < 1e-9, "{end}");
    assert!((at(&r, "actuator.O", 0.605) - 0.01).abs() < 1e-12);
    // the output keeps its unit through the connection to the valve
    let mm = r.get_in("actuator.O", "mm").unwrap();
    assert!((mm[r.time.iter().position(|t| (t - 2.0).abs() < 1e-9).unwrap()] - 10.0).abs() < 1e-9);
    // extending: P-A fully open (2 mm²), turbulent
    let rho = HydraulicFluid::default().properties().unwrap().rho;
    let p = at(&r, "cylinder.A.p", 0.9);
    let q = at(&r, "valve.orifice_pa.q", 0.9);
    let by_hand = 0.7 * 2e-6 * (2.0 * (demo::SUPPLY - p) / rho).sqrt();
    assert!((q / by_hand - 1.0).abs() < 1e-6, "{q} vs {by_hand}");
    // at rest at the stroke: supply pressure on the piston against the
    // spring and the cap's contact, K_c·(x − s) + k·x = p·A
    let (area, s, kc) = (1e-3, 0.1, 1e6);
    let x_end = (demo::SUPPLY * area + kc * s) / (kc + demo::SPRING);
    let x = at(&r, "cylinder.P", 2.4);
    assert!((x - x_end).abs() < 1e-6, "{x} vs {x_end}");
    // de-energised at 2.5 s: A-T vents the cylinder and the spring returns it
    let back = at(&r, "cylinder.P", 4.4);
    assert!(back.abs() < 5e-4, "{back}");
}
