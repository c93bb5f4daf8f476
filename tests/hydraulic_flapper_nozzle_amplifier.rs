//! The flapper-nozzle demo against the hand-derived quasi-static bridge: with
//! turbulent inlet and nozzle orifices in series, each control pressure is
//! p = p_s·A_in²/(A_in² + A_n²), A_n = A_max/h_max·(h₀ ± x), and the spool
//! settles where the spring balances (p₁ − p₂)·A.

mod common;
#[allow(dead_code)]
#[path = "../examples/hydraulic_flapper_nozzle_amplifier.rs"]
mod demo;

use common::at;
use hydro::core::dae::{ErrorTest, OrderRise};
use hydro::prelude::*;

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

#[test]
fn the_spools_inertial_force_does_not_fail_the_steps() {
    // the spool's inertial force is the 2 mN difference of 700 N pressure
    // and spring forces: measured against its own size (IDA's test) it
    // failed almost every step; against its equation's terms it does not,
    // and both runs agree to their tolerance (IDA's test with IDA's order
    // rise, which it fails with)
    let run = |error_test, order_rise| {
        let opts = SimOptions {
            error_test,
            order_rise,
            ..demo::options(2.0)
        };
        simulate(demo::circuit().build().unwrap(), &opts).unwrap()
    };
    let (scaled, ida) = (
        run(ErrorTest::EquationScaled, OrderRise::NearlyConstant),
        run(ErrorTest::All, OrderRise::Ida),
    );
    assert!(
        ida.stats.error_test_fails * 10 > ida.stats.steps * 9,
        "{:?}",
        ida.stats
    );
    assert!(
        scaled.stats.steps * 10 < ida.stats.steps,
        "{:?}",
        scaled.stats
    );
    let (a, b) = (
        scaled.get("spool_sensor.P").unwrap(),
        ida.get("spool_sensor.P").unwrap(),
    );
    let range = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for (x, y) in a.iter().zip(&b) {
        assert!((x - y).abs() < 1e-3 * range, "{x} vs {y}");
    }
}

#[test]
fn the_order_rises_out_of_backward_eulers_cycle() {
    // at rtol 1e-6 the circuit falls, from 1.34 s, into steps of backward
    // Euler that pass at h and fail at 2h (its spool and chambers a mode
    // pair at 2.1e4 rad/s): with IDA's rule the order never rises, h never
    // being the same two steps running (5,503 steps); counting steps within
    // 10 % as one size it rises, in fewer than half the steps and at least
    // as close to a run at rtol 1e-8
    let run = |rtol: f64, order_rise| {
        let opts = SimOptions {
            rtol,
            atol: 1e-2 * rtol,
            order_rise,
            ..demo::options(2.0)
        };
        simulate(demo::circuit().build().unwrap(), &opts).unwrap()
    };
    let reference = run(1e-8, OrderRise::Ida);
    let (ida, nearly) = (
        run(1e-6, OrderRise::Ida),
        run(1e-6, OrderRise::NearlyConstant),
    );
    let error = |r: &hydro::core::results::Results| {
        let (a, b) = (
            r.get("spool_sensor.P").unwrap(),
            reference.get("spool_sensor.P").unwrap(),
        );
        assert_eq!(a.len(), b.len());
        let range = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        a.iter()
            .zip(&b)
            .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
            / range
    };
    let (e_ida, e_nearly) = (error(&ida), error(&nearly));
    assert!(
        nearly.stats.steps * 2 < ida.stats.steps,
        "{} vs {} steps",
        nearly.stats.steps,
        ida.stats.steps
    );
    assert!(
        e_nearly <= e_ida && e_nearly < 1e-5,
        "{e_nearly:e} vs {e_ida:e} of the range"
    );
}
