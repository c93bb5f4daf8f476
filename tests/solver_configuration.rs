//! Solver Configuration: start from steady state, the constraint residual
//! tolerance with and without automatic function scaling, and bad values
//! (the tolerance's failure path: hydro-core/tests/initial_conditions.rs).

use hydro::core::network::SimError;
use hydro::core::results::Results;
use hydro::prelude::*;

/// Supply → orifice → constant volume chamber → orifice → tank, with an
/// optional Solver Configuration.
fn divider(config: Option<SolverConfiguration>, area2: f64) -> Circuit {
    let mut c = Circuit::new();
    let s = c.add("supply", Source::new(Signal::Constant(1e7)));
    let src = c.add("src", IdealHydraulicPressureSource::default());
    let o1 = c.add("o1", FixedOrifice::default());
    let o2 = c.add("o2", FixedOrifice::default().area(area2));
    let ch = c.add("chamber", ConstantVolumeChamber::default());
    let f = c.add("fluid", CustomHydraulicFluid::default());
    let g = c.add("g", HydraulicReference);
    c.connect_signal(s.Y, src.S);
    c.connect(src.P, o1.A);
    c.connect(o1.B, ch.A);
    c.connect(o2.A, ch.A);
    c.connect(o2.B, g.A);
    c.connect(src.T, g.A);
    c.connect(f.A, ch.A);
    if let Some(config) = config {
        let cfg = c.add("solver", config);
        c.connect(cfg.A, ch.A);
    }
    c
}

fn run(config: Option<SolverConfiguration>, area2: f64) -> Result<Results, SimError> {
    let opts = SimOptions {
        t1: 1e-3,
        ..SimOptions::default()
    };
    simulate(divider(config, area2).build().unwrap(), &opts)
}

#[test]
fn steady_state_start_splits_the_supply_between_equal_orifices() {
    // two equal turbulent orifices in series carry the same flow, so each
    // drops half of the supply; the chamber starts there and stays
    let r = run(
        Some(SolverConfiguration::default().steady_state(true)),
        1e-4,
    )
    .unwrap();
    let p = r.get("chamber.p").unwrap();
    assert!((p[0] - 5e6).abs() < 1e-3, "start {}", p[0]);
    assert!((p[p.len() - 1] - 5e6).abs() < 1e-3);
    let q = r.get("o1.q").unwrap()[0];
    let by_hand = 0.7 * 1e-4 * (2.0 / 850.0 * 5e6f64).sqrt();
    assert!((q / by_hand - 1.0).abs() < 1e-9, "{q} vs {by_hand}");
    // without the block (or with it off) the chamber starts at its p0 = 0 and fills
    let transient = run(None, 1e-4).unwrap();
    assert!(transient.get("chamber.p").unwrap()[0].abs() < 1e-9);
}

#[test]
fn every_equation_meets_the_constraint_residual_tolerance() {
    for scaling in [false, true] {
        let config = SolverConfiguration::default()
            .steady_state(true)
            .constraint_tolerance(1e-13)
            .function_scaling(scaling);
        let r = run(Some(config), 2e-4).unwrap();
        let p0 = r.get("chamber.p").unwrap()[0];
        // the flow balance at the chamber, by hand: A1²(p_s - p) = A2²·p
        let by_hand = 1e7 / 5.0;
        assert!(
            (p0 / by_hand - 1.0).abs() < 1e-12,
            "scaling {scaling}: {p0}"
        );
    }
}

#[test]
fn a_non_positive_tolerance_is_refused_by_name() {
    let c = divider(
        Some(SolverConfiguration::default().constraint_tolerance(0.0)),
        1e-4,
    );
    let Err(err) = c.build() else {
        panic!("a zero tolerance was accepted")
    };
    let err = err.to_string();
    assert!(
        err.contains("solver") && err.contains("constraint_tolerance"),
        "{err}"
    );
}
