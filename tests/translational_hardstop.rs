//! The hard-stop demo: the second mass follows the first only across the
//! gap, so x₁ − x₂ is bounded by the stop's bounds (±5 mm) plus the contact
//! penetration (force / stiffness, here under 0.01 mm), and reaches both.

mod common;

use common::run_model;
use hydro::prelude::*;

#[allow(dead_code)]
#[path = "../examples/translational_hardstop.rs"]
mod demo;

#[test]
fn relative_displacement_spans_the_gap_and_no_more() {
    let r = demo::run(4.0).unwrap();
    let x1 = r.get("sensor1.P").unwrap();
    let x2 = r.get("sensor2.P").unwrap();
    let rel: Vec<f64> = x1.iter().zip(&x2).map(|(a, b)| a - b).collect();
    let max = rel.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let min = rel.iter().cloned().fold(f64::INFINITY, f64::min);
    assert!((max - 0.005).abs() < 1e-4, "max x1 - x2 = {max}");
    assert!((min + 0.005).abs() < 1e-4, "min x1 - x2 = {min}");
    // the stop's own state is the same relative displacement
    let delta = r.get("stop.delta").unwrap();
    for (d, q) in delta.iter().zip(&rel) {
        assert!((d - q).abs() < 1e-6);
    }
    // the driven mass follows the velocity source exactly: x1 = 0.1/π·(1 − cos πt)
    for (t, x) in r.time.iter().zip(&x1) {
        let exact = 0.1 / std::f64::consts::PI * (1.0 - (std::f64::consts::PI * t).cos());
        assert!((x - exact).abs() < 1e-5, "t {t}: x1 {x} vs {exact}");
    }
}

#[test]
fn looser_tolerances_follow_the_bounces_instead_of_stopping_as_chattering() {
    // at rtol 1e-3, 2e-3 and 3e-4 the run used to stop as chattering (at
    // 0.36 s, 0.35 s, 1.48 s): after a separation at 1.6 mm/s, the restart's
    // first backward-Euler step (1.3 ms) carried the 1.3 ms flight back into
    // contact, and the line it interpolates put the return at the
    // separation itself, over and over. (Which bounces follow depends on the
    // tolerance: x₂ at rtol 1e-5 is 1.6 mm off the demo's 1e-6, at 1e-7
    // 0.013 mm; so the loose runs are held to the physics, not to x₂.)
    for rtol in [1e-3, 2e-3, 3e-4] {
        let opts = SimOptions {
            rtol,
            ..demo::options(4.0)
        };
        let r = simulate(demo::circuit().build().unwrap(), &opts).unwrap();
        assert!(
            r.stats.roots > 50,
            "rtol {rtol}: {} contacts",
            r.stats.roots
        );
        held_to_the_physics(&r, &format!("rtol {rtol}"));
    }
}

/// Within the gap or in contact by less than 0.1 mm; the driven mass on
/// x1 = 0.1/π·(1 − cos πt) to 0.5 % of its 31.8 mm amplitude.
fn held_to_the_physics(r: &hydro::core::results::Results, case: &str) {
    let x1 = r.get("sensor1.P").unwrap();
    let x2 = r.get("sensor2.P").unwrap();
    for ((t, a), b) in r.time.iter().zip(x1).zip(x2) {
        assert!(
            (a - b).abs() < 0.005 + 1e-4,
            "{case}, t {t}: x1 - x2 = {}",
            a - b
        );
        let exact = 0.1 / std::f64::consts::PI * (1.0 - (std::f64::consts::PI * t).cos());
        assert!(
            (a - exact).abs() < 1.5e-4,
            "{case}, t {t}: x1 {a} vs {exact}"
        );
    }
}

#[test]
fn stiff_stops_run_to_their_end() {
    // a steel-like contact, 1e9 to 1e11 N/m: at each contact the restart's
    // consistent initialisation stalled on IDA's matrix, whose h_ic (2 µs)
    // is long against the contact's k/d (6.7e6 /s at 1e9 N/m); the run went
    // on from the state before the contact, whose force of 0 the first
    // step's error test then measured against the contact's d·v at every h,
    // and stopped (at 3.54 s, 5.60 s and 0.18 s)
    let text = std::fs::read_to_string("models/translational_hardstop.toml").unwrap();
    for (k_lower, k_upper, rtol) in [(1e9, 10e6, 1e-3), (1e10, 1e10, 1e-4), (1e11, 1e11, 1e-3)] {
        let case = format!("k {k_lower:e} / {k_upper:e} N/m, rtol {rtol}");
        let settings = [
            format!("stop.k_lower={k_lower}"),
            format!("stop.k_upper={k_upper}"),
            format!("simulation.rtol={rtol}"),
        ];
        let r = run_model(&text, &settings, &case);
        assert_eq!(r.time.last(), Some(&6.0), "{case}");
        assert!(r.stats.roots > 50, "{case}: {} contacts", r.stats.roots);
        held_to_the_physics(&r, &case);
    }
}
