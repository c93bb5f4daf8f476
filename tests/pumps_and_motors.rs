//! Pumps and motors at their nominal point, against the manual's equations
//! by hand: at ν = ν_nom, ω = ω_nom and p = p_nom the leakage is exactly
//! (1 − η_V) of the displacement flow.

mod common;

use hydro::core::results::Results;
use hydro::prelude::*;

/// Runs a machine between a pressure source (inlet at tank, outlet at `p`)
/// with its shaft at `w`; `wire` connects (inlet, outlet, shaft).
fn run<C: hydro::core::component::Component>(
    machine: C,
    p: f64,
    w: f64,
    wire: impl Fn(
        &mut Circuit,
        &C::Ports,
        hydro::core::component::Port<hydro::lib::foundation::domains::Hydraulic>,
        hydro::core::component::Port<hydro::lib::foundation::domains::Hydraulic>,
        hydro::core::component::Port<hydro::lib::foundation::domains::Rotational>,
    ),
) -> Results {
    let mut c = Circuit::new();
    let ps = c.add("p", Source::new(Signal::Constant(p)));
    let ws = c.add("w", Source::new(Signal::Constant(w)));
    let src = c.add("src", IdealHydraulicPressureSource::default());
    let drive = c.add("drive", IdealAngularVelocitySource::default());
    let m = c.add("m", machine);
    let tank = c.add("tank", HydraulicReference);
    let frame = c.add("frame", MechanicalRotationalReference);
    let fluid = c.add("fluid", CustomHydraulicFluid::default());
    c.connect_signal(ps.Y, src.S);
    c.connect_signal(ws.Y, drive.S);
    c.connect(src.T, tank.A);
    c.connect(fluid.A, src.P);
    c.connect(drive.C, frame.R);
    wire(&mut c, &m, tank.A, src.P, drive.R);
    common::run(c, 0.01)
}

fn last(r: &Results, n: &str) -> f64 {
    *r.get(n).unwrap().last().unwrap()
}

#[test]
fn fixed_displacement_pump_delivers_its_volumetric_efficiency() {
    let r = run(
        FixedDisplacementPump::default(),
        1e7,
        188.0,
        |c, m, tank, out, shaft| {
            c.connect(m.T, tank);
            c.connect(m.P, out);
            c.connect(m.S, shaft);
        },
    );
    assert!((last(&r, "m.q") - 5e-6 * 188.0 * 0.92).abs() < 1e-12);
    assert!((last(&r, "m.t") - 5e-6 * 1e7 / (0.8 / 0.92)).abs() < 1e-9);
}

#[test]
fn hydraulic_motor_consumes_its_leakage_and_delivers_torque() {
    // outlet B at tank, inlet A at 1e7 Pa
    let r = run(
        HydraulicMotor::default(),
        1e7,
        188.0,
        |c, m, tank, high, shaft| {
            c.connect(m.A, high);
            c.connect(m.B, tank);
            c.connect(m.S, shaft);
        },
    );
    assert!((last(&r, "m.q") - 5e-6 * 188.0 * 1.08).abs() < 1e-12);
    assert!(
        (last(&r, "m.t") + 5e-6 * 1e7 * 0.8 / 0.92).abs() < 1e-9,
        "delivered torque"
    );
}

#[test]
fn variable_pump_scales_with_its_control_and_compensator_cuts_off() {
    let mut c = Circuit::new();
    let x = c.add("x", Source::new(Signal::Constant(0.0025)));
    let pump = c.add("pump", VariableDisplacementPump::default());
    let comp = c.add(
        "comp",
        VariableDisplacementPressureCompensatedPump::default(),
    );
    let ps = c.add("p", Source::new(Signal::Constant(1.03e7)));
    let src = c.add("src", IdealHydraulicPressureSource::default());
    let ws = c.add("w", Source::new(Signal::Constant(188.0)));
    let drive = c.add("drive", IdealAngularVelocitySource::default());
    let tank = c.add("tank", HydraulicReference);
    let frame = c.add("frame", MechanicalRotationalReference);
    let fluid = c.add("fluid", CustomHydraulicFluid::default());
    c.connect_signal(x.Y, pump.C);
    c.connect_signal(ps.Y, src.S);
    c.connect_signal(ws.Y, drive.S);
    c.connect(src.T, tank.A);
    c.connect(fluid.A, src.P);
    c.connect(drive.C, frame.R);
    for (t, p, s) in [(pump.T, pump.P, pump.S), (comp.T, comp.P, comp.S)] {
        c.connect(t, tank.A);
        c.connect(p, src.P);
        c.connect(s, drive.R);
    }
    let r = common::run(c, 0.01);
    // half stroke: D = D_max/2; leakage sized with D_max (errata) at p = 1.03e7
    let k_leak = 5e-6 * 188.0 * 0.15 / 1e7;
    assert!((last(&r, "pump.q") - (2.5e-6 * 188.0 - k_leak * 1.03e7)).abs() < 1e-12);
    // compensator: p = p_set + p_reg/2 → D = D_max/2
    assert!((last(&r, "comp.q") - (2.5e-6 * 188.0 - k_leak * 1.03e7)).abs() < 1e-12);
}
