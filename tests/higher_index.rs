//! Circuits of index two: those the solver runs (structural detection, the
//! algebraic unknowns out of the error test) and the diagnostic of those it
//! cannot initialise, which names the states fixed by constraints.

use hydro::prelude::*;

/// An ideal pressure source straight on a cylinder's rod-side chamber: the
/// chamber's pressure is a state that the source fixes.
fn source_on_chamber() -> Circuit {
    let mut c = Circuit::new();
    let s = c.add("p", Source::new(Signal::Constant(1e6)));
    let src = c.add("source", IdealHydraulicPressureSource::default());
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", HydraulicFluid::default());
    let cyl = c.add(
        "cylinder",
        DoubleActingHydraulicCylinder::default().x0(0.05),
    );
    let feed = c.add("feed", FixedOrifice::default());
    let frame = c.add("frame", MechanicalTranslationalReference);
    let load = c.add("load", Mass::default());
    c.connect_signal(s.Y, src.S);
    c.connect(src.T, tank.A);
    c.connect(src.P, cyl.B);
    c.connect(src.P, feed.A);
    c.connect(feed.B, cyl.A);
    c.connect(fluid.A, cyl.A);
    c.connect(cyl.C, frame.R);
    c.connect(cyl.R, load.M);
    c
}

#[test]
fn an_ideal_source_fixing_a_state_is_diagnosed_by_name() {
    let net = source_on_chamber().build().unwrap();
    assert!(net.high_index());
    let note = net.index_diagnostic().unwrap();
    assert!(
        note.contains("index two") && note.contains("cylinder."),
        "{note}"
    );
    let opts = SimOptions {
        t1: 0.1,
        ..SimOptions::default()
    };
    let Err(e) = simulate(net, &opts) else {
        panic!("an index-2 start was accepted")
    };
    assert!(
        e.reason.contains("index two") && e.reason.contains("cylinder."),
        "{}",
        e.reason
    );
    assert_eq!(e.t, 0.0);
}

#[test]
fn an_index_one_circuit_has_no_diagnostic() {
    let mut c = Circuit::new();
    let s = c.add("p", Source::new(Signal::Constant(1e6)));
    let src = c.add("source", IdealHydraulicPressureSource::default());
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", CustomHydraulicFluid::default());
    let o = c.add("orifice", FixedOrifice::default());
    let ch = c.add("chamber", ConstantVolumeChamber::default());
    c.connect_signal(s.Y, src.S);
    c.connect(src.T, tank.A);
    c.connect(src.P, o.A);
    c.connect(o.B, ch.A);
    c.connect(fluid.A, ch.A);
    let net = c.build().unwrap();
    assert!(!net.high_index());
    assert_eq!(net.index_diagnostic(), None);
}
