//! The flexible-clamping demo: in steady motion the piston force is the
//! constant load plus the viscous friction, the case deflects by that force
//! over the clamping stiffness, and the rod's absolute position is the
//! case's plus the piston's stroke in the case.

mod common;
#[allow(dead_code)]
#[path = "../examples/cylinder_da_flexible_clamping.rs"]
mod demo;

use common::at;

#[test]
fn case_deflects_by_the_cylinder_force() {
    let r = demo::run(2.0).unwrap();
    for (t, dir) in [(0.6, 1.0), (1.7, -1.0)] {
        let force = at(&r, "cylinder.A.p", t) * 1e-3 - at(&r, "cylinder.B.p", t) * 5e-4;
        let v = at(&r, "rod_sensor.V", t);
        assert!(v * dir > 0.01, "moving at {t}: {v}");
        // the load opposes extension; the friction opposes the motion
        let by_hand = demo::LOAD + demo::LOAD_FRICTION * v;
        assert!(
            (force / by_hand - 1.0).abs() < 0.01,
            "t {t}: {force} vs {by_hand}"
        );
        let case = at(&r, "case_sensor.P", t);
        assert!(
            (-case * demo::CLAMP_STIFFNESS / force - 1.0).abs() < 0.01,
            "t {t}: case {case} for {force} N"
        );
    }
    for k in (0..r.time.len()).step_by(50) {
        let abs = r.get("rod_sensor.P").unwrap()[k];
        let rel = r.get("cylinder.sensor.P").unwrap()[k];
        let case = r.get("case_sensor.P").unwrap()[k];
        assert!((abs - (case + rel)).abs() < 1e-6, "at {}", r.time[k]);
    }
}
