//! The 3-way valve / differential cylinder demo against the hand results:
//! rod speed q/A_A and cap pressure b·v/A_A in the conventional connection,
//! q/(A_A − A_B) and b·v/(A_A − A_B) in the differential one.

mod common;
#[allow(dead_code)]
#[path = "../examples/circuit_3_way_valve_diff_cylinder.rs"]
mod demo;

use common::at;

#[test]
fn differential_connection_doubles_the_speed_and_halves_the_force_area() {
    let r = demo::run(3.0).unwrap();
    let (q, aa, ab, b) = (demo::PUMP_FLOW, demo::AREA_A, demo::AREA_B, demo::FRICTION);
    // conventional: the rod side vents to the tank
    let v = at(&r, "rod_sensor.V", 1.0);
    assert!((v / (q / aa) - 1.0).abs() < 1e-3, "{v}");
    let p = at(&r, "cylinder.A.p", 1.0);
    let rod_side = at(&r, "cylinder.B.p", 1.0);
    // the rod side's outflow A_B·v through the open A-T path is a small drop
    assert!(
        ((p * aa - rod_side * ab) / (b * v) - 1.0).abs() < 1e-3,
        "{p}"
    );
    // differential: the rod side's outflow joins the pump flow
    let v = at(&r, "rod_sensor.V", 2.8);
    assert!((v / (q / (aa - ab)) - 1.0).abs() < 1e-3, "{v}");
    let p = at(&r, "cylinder.A.p", 2.8);
    let rod_side = at(&r, "cylinder.B.p", 2.8);
    assert!(((p * aa - rod_side * ab) / (b * v) - 1.0).abs() < 1e-3);
    // both chambers near one pressure (the P-A path's drop is small): the
    // force acts on A_A − A_B
    assert!((p / (b * v / (aa - ab)) - 1.0).abs() < 0.02, "{p}");
}
