//! Valve actuators: the 2-position motion profile (errata's proposal), its
//! interruption rule, the 3-position composite and the servo actuator's
//! first-order-plus-integrator response, against hand-derived values.

mod common;

use hydro::core::results::Results;
use hydro::prelude::*;

fn at(r: &Results, name: &str, t: f64) -> f64 {
    let k = r
        .time
        .iter()
        .position(|x| (x - t).abs() < 1e-9)
        .expect("an output at t");
    r.get(name).unwrap()[k]
}

fn profile(u: f64) -> f64 {
    if u < 1.0 / 3.0 {
        0.0
    } else if u < 2.0 / 3.0 {
        (3.0 * u - 1.0).powi(2) / 3.0
    } else if u < 1.0 {
        1.0 / 3.0 + 2.0 / 3.0 * (3.0 * u - 2.0)
    } else {
        1.0
    }
}

fn run(signal: Signal, t1: f64) -> Results {
    let mut c = Circuit::new();
    let s = c.add("u", Source::new(signal));
    let act = c.add("act", TwoPositionValveActuator::default());
    c.connect_signal(s.Y, act.I);
    simulate(
        c.build().unwrap(),
        &SimOptions {
            t1,
            output_step: Some(1e-3),
            rtol: 1e-8,
            atol: 1e-12,
            ..SimOptions::default()
        },
    )
    .unwrap()
}

#[test]
fn two_position_actuator_follows_the_three_phase_profile() {
    // switched on at t = 0.1 s (24 V step), t_on = 0.1 s, stroke 10 mm
    let r = run(
        Signal::Step {
            time: 0.1,
            before: 0.0,
            after: 24.0,
        },
        0.3,
    );
    for t in [0.05, 0.12, 0.14, 0.15, 0.17, 0.19, 0.25] {
        let want = if t < 0.1 {
            0.0
        } else {
            0.01 * profile((t - 0.1) / 0.1)
        };
        assert!(
            (at(&r, "act.O", t) - want).abs() < 1e-9,
            "t {t}: {} vs {want}",
            at(&r, "act.O", t)
        );
    }
}

#[test]
fn interrupted_transition_returns_in_proportion() {
    // on at 0.1, off at 0.15 (half-way in time: x = stroke/12); the way back takes
    // t_off·x/stroke = 0.1/12 s and follows the same profile
    let pulse = Signal::Pulse {
        amplitude: 24.0,
        period: 10.0,
        width: 0.5,
        delay: 0.1,
    };
    let r = run(pulse, 0.3);
    let x_off = 0.01 * profile(0.5);
    let back = 0.1 * x_off / 0.01;
    for t in [0.152, 0.155, 0.157, 0.16, 0.2] {
        let want = x_off * (1.0 - profile((t - 0.15) / back));
        assert!(
            (at(&r, "act.O", t) - want).abs() < 1e-9,
            "t {t}: {} vs {want}",
            at(&r, "act.O", t)
        );
    }
}

#[test]
fn three_position_actuator_adds_its_halves() {
    let mut c = Circuit::new();
    let a = c.add(
        "a",
        Source::new(Signal::Step {
            time: 0.05,
            before: 0.0,
            after: 24.0,
        }),
    );
    let b = c.add("b", Source::new(Signal::Constant(0.0)));
    let act = c.add("act", ThreePositionValveActuator::default());
    c.connect_signal(a.Y, act.A);
    c.connect_signal(b.Y, act.B);
    let r = simulate(
        c.build().unwrap(),
        &SimOptions {
            t1: 0.3,
            output_step: Some(1e-3),
            ..SimOptions::default()
        },
    )
    .unwrap();
    assert!(
        (at(&r, "act.O", 0.2) - 0.01).abs() < 1e-9,
        "extended positive"
    );
    // started from "Extended negative": the B half sits at −x_s
    let mut c = Circuit::new();
    let a = c.add("a", Source::new(Signal::Constant(0.0)));
    let b = c.add("b", Source::new(Signal::Constant(0.0)));
    let act = c.add(
        "act",
        ThreePositionValveActuator::default().initial("Extended negative"),
    );
    c.connect_signal(a.Y, act.A);
    c.connect_signal(b.Y, act.B);
    let r = common::run(c, 0.01);
    assert!((r.get("act.O").unwrap()[0] + 0.01).abs() < 1e-12);
}

#[test]
fn servo_actuator_rate_is_limited_by_the_saturation() {
    // a 1 m command step: the error saturates at 0.3, so the integrator state ramps at K·S
    let mut c = Circuit::new();
    let s = c.add(
        "cmd",
        Source::new(Signal::Step {
            time: 0.0,
            before: 0.0,
            after: 1.0,
        }),
    );
    let act = c.add("act", ProportionalAndServoValveActuator::default());
    c.connect_signal(s.Y, act.I);
    let r = simulate(
        c.build().unwrap(),
        &SimOptions {
            t1: 0.05,
            output_step: Some(1e-4),
            rtol: 1e-8,
            atol: 1e-12,
            ..SimOptions::default()
        },
    )
    .unwrap();
    let t = 1e-3;
    let x1 = at(&r, "act.x1", t);
    assert!((x1 - 377.0 * 0.3 * t).abs() < 1e-6, "x1 {x1}");
    // it settles on the command
    assert!((r.get("act.O").unwrap().last().unwrap() - 1.0).abs() < 1e-3);
}

#[test]
fn a_command_rising_within_a_nanosecond_is_followed() {
    // a time table with a near-vertical segment: after the restart at its
    // first breakpoint y' is 2.4e10, and the first step must still advance t
    use hydro::core::table::{Curve, Extrapolation, Method};
    let eps = 1e-9;
    let curve = Curve::new(
        &[0.0, 1.0, 1.0 + eps],
        &[0.0, 0.0, 24.0],
        Method::Linear,
        Extrapolation::FromLastPoint,
    )
    .unwrap();
    let mut c = Circuit::new();
    let a = c.add("a", Source::new(Signal::Table(curve)));
    let act = c.add("act", TwoPositionValveActuator::default());
    c.connect_signal(a.Y, act.I);
    let r = common::run(c, 1.5);
    let x = r.get("act.O").unwrap();
    assert!((x[x.len() - 1] - 0.01).abs() < 1e-12, "extended");
}
