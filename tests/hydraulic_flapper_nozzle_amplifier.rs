//! The flapper-nozzle demo against the hand-derived quasi-static bridge: with
//! turbulent inlet and nozzle orifices in series, each control pressure is
//! p = p_s·A_in²/(A_in² + A_n²), A_n = A_max/h_max·(h₀ ± x), and the spool
//! settles where the spring balances (p₁ − p₂)·A.

mod common;
#[allow(dead_code)]
#[path = "../examples/hydraulic_flapper_nozzle_amplifier.rs"]
mod demo;

use common::at;

#[test]
fn control_pressures_and_spool_follow_the_bridge() {
    let r = demo::run(1.6).unwrap();
    let pressure = |nozzle_opening: f64| {
        let an = demo::NOZZLE_GAIN * nozzle_opening + 1e-12;
        let ai = demo::INLET_AREA;
        demo::SUPPLY * ai * ai / (ai * ai + an * an)
    };
    // flapper at its extremes (the spool at rest there)
    for (t, x) in [(0.5, demo::FLAPPER), (1.5, -demo::FLAPPER)] {
        let p1 = pressure(demo::NOZZLE_OPENING + x);
        let p2 = pressure(demo::NOZZLE_OPENING - x);
        let (s1, s2) = (at(&r, "chamber1.p", t), at(&r, "chamber2.p", t));
        assert!((s1 / p1 - 1.0).abs() < 1e-3, "t {t}: p1 {s1} vs {p1}");
        assert!((s2 / p2 - 1.0).abs() < 1e-3, "t {t}: p2 {s2} vs {p2}");
        let spool = (p1 - p2) * demo::PISTON_AREA / demo::SPRING;
        let got = at(&r, "spool_sensor.P", t);
        assert!(
            (got / spool - 1.0).abs() < 1e-2,
            "t {t}: spool {got} vs {spool}"
        );
    }
}
