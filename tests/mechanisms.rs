//! Mechanisms and rotational blocks in circuits, against hand-derived answers.

mod common;

use hydro::prelude::*;

#[test]
fn gear_box_scales_speed_and_torque() {
    // input shaft at 10 rad/s through N = 5; a damper of 0.2 N·m·s/rad on the output
    let mut c = Circuit::new();
    let w = c.add("w", Source::new(Signal::Constant(10.0)));
    let src = c.add("src", IdealAngularVelocitySource::default());
    let gear = c.add("gear", GearBox::default());
    let damper = c.add("load", RotationalDamper::default().d(0.2));
    let sensor = c.add("torque", IdealTorqueSensor::default());
    let frame = c.add("frame", MechanicalRotationalReference);
    c.connect_signal(w.Y, src.S);
    c.connect(src.C, frame.R);
    c.connect(src.R, sensor.R);
    c.connect(sensor.C, gear.S);
    c.connect(gear.O, damper.R);
    c.connect(damper.C, frame.R);
    let r = common::run(c, 0.1);
    let last = |n: &str| *r.get(n).unwrap().last().unwrap();
    assert!((last("gear.O.w") - 2.0).abs() < 1e-9, "output speed ω_S/N");
    // load torque D·ω_O = 0.4 N·m at the output is 0.4/N = 0.08 N·m at the input
    assert!((last("load.t") - 0.4).abs() < 1e-9);
    assert!(
        (last("torque.T") - 0.08).abs() < 1e-9,
        "{}",
        last("torque.T")
    );
}

#[test]
fn wheel_and_lever_transmit_power_without_loss() {
    // an axle at 4 rad/s drives a wheel of 0.05 m radius pushing a damper through a lever
    let mut c = Circuit::new();
    let w = c.add("w", Source::new(Signal::Constant(4.0)));
    let src = c.add("src", IdealAngularVelocitySource::default());
    let wheel = c.add("wheel", WheelAndAxle::default());
    let lever = c.add("lever", Lever::default().l_ac(0.1).l_bc(0.3));
    let d = c.add("d", TranslationalDamper::default().d(100.0));
    let rot = c.add("rot", MechanicalRotationalReference);
    let frame = c.add("frame", MechanicalTranslationalReference);
    c.connect_signal(w.Y, src.S);
    c.connect(src.C, rot.R);
    c.connect(src.R, wheel.A);
    c.connect(wheel.P, lever.A);
    c.connect(lever.B, frame.R);
    c.connect(lever.C, d.R);
    c.connect(d.C, frame.R);
    let r = common::run(c, 0.1);
    let last = |n: &str| *r.get(n).unwrap().last().unwrap();
    // v_A = r·ω = 0.2 m/s; v_C = K_AC·v_A with K_AC = 0.3/0.4
    assert!((last("wheel.P.v") - 0.2).abs() < 1e-12);
    assert!((last("lever.C.v") - 0.15).abs() < 1e-12);
    // power: damper 100·0.15² = 2.25 W = torque into the axle × ω
    let power_in = last("wheel.t") * 4.0;
    assert!((power_in.abs() - 2.25).abs() < 1e-9, "{power_in}");
}

#[test]
fn inertia_on_a_spring_oscillates_at_its_natural_frequency() {
    // J = 0.01, K = 10 → ω_n = 31.62 rad/s; released from 0.1 rad
    let mut c = Circuit::new();
    let j = c.add("j", Inertia::default().inertia(0.01));
    let k = c.add("k", RotationalSpring::default().k(10.0).x0(0.1));
    let frame = c.add("frame", MechanicalRotationalReference);
    c.connect(j.I, k.R);
    c.connect(k.C, frame.R);
    let r = simulate(
        c.build().unwrap(),
        &SimOptions {
            t1: 0.5,
            output_step: Some(0.01),
            rtol: 1e-8,
            atol: 1e-10,
            ..SimOptions::default()
        },
    )
    .unwrap();
    let wn = (10.0f64 / 0.01).sqrt();
    for (t, x) in r.time.iter().zip(r.get("k.x").unwrap()) {
        assert!((x - 0.1 * (wn * t).cos()).abs() < 1e-5, "t {t}: {x}");
    }
}
