//! What the solver does at a switch: a law declared `no_event` (continuous
//! across its switching surface, as the tube regimes) is no event at all, a
//! relation whose two laws agree on its surface switches without a restart,
//! one that makes the residual jump restarts, and the answers stay those of
//! the laws. (The dead zone into an
//! integrator, exact through two switches without a restart, is in
//! `physical_signals.rs`.) A run whose events chatter stops and names the
//! relation.

#[allow(dead_code)]
#[path = "../examples/translational_hardstop.rs"]
mod hardstop;
#[allow(dead_code)]
#[path = "../examples/long_pipeline.rs"]
mod long_pipeline;

#[test]
fn tube_regime_switches_along_a_line_are_no_events() {
    let r = long_pipeline::run(10, 0.1, None).unwrap();
    // the tubes' regime laws make no crossing; the one located is the end
    // orifice's laminar-turbulent switch (an event, without a restart)
    assert_eq!(r.stats.roots, 1, "{} crossings", r.stats.roots);
    assert_eq!(r.stats.restarts, 0);
    // the orifice at the end obeys its law at every output: q = Cd·A·√(2p/ρ)
    // in the turbulent regime (the whole run past the first wave)
    let rho = 850.0; // the Custom Hydraulic Fluid's default density
    let (p, q) = (r.get("pipe.B.p").unwrap(), r.get("orifice.q").unwrap());
    for k in 0..r.time.len() {
        if p[k] > 1e5 {
            let law = 0.7 * 0.1e-4 * (2.0 * p[k] / rho).sqrt();
            // to the corrector's tolerance at the steps
            assert!((q[k] / law - 1.0).abs() < 1e-3, "{} vs {law}", q[k]);
        }
    }
}

#[test]
fn a_contact_with_damping_restarts() {
    // the hard stop's force jumps by D·v at contact: the residual is not
    // continuous, so each contact is a restart
    let r = hardstop::run(1.0).unwrap();
    assert!(r.stats.restarts > 0 && r.stats.restarts <= r.stats.roots);
}

#[test]
fn a_line_at_rest_keeps_no_subnormal_value() {
    // ahead of the wave the solution is zero; the linear solve's coupling
    // spreads each correction over the whole line, decaying segment by
    // segment, and without the solver's flush of negligible corrections
    // (below 1e-290) the unexcited part fell into the subnormal range
    let r = long_pipeline::run(200, 0.002, None).unwrap();
    let mut values = 0;
    for name in r.names() {
        for v in r.get(name).unwrap() {
            assert!(!v.is_subnormal(), "{name}: {v:e}");
            values += 1;
        }
    }
    assert!(values > 1000);
}

#[test]
fn a_line_of_tube_switches_converges_as_the_tolerance_tightens() {
    // the tubes' regime changes are taken without location: the answer at
    // rtol 1e-5 is within 5e-4 (of the signal's range) of the one at 1e-7;
    // located one by one with restarts it was 9.3e-4 off on this line
    use hydro::prelude::*;
    let run = |rtol: f64| {
        let opts = SimOptions {
            t1: 0.1,
            rtol,
            output_step: Some(1e-3),
            ..SimOptions::default()
        };
        simulate(long_pipeline::circuit(30).build().unwrap(), &opts).unwrap()
    };
    let (coarse, fine) = (run(1e-5), run(1e-7));
    for name in ["pipe.B.p", "orifice.q"] {
        let (c, f) = (coarse.get(name).unwrap(), fine.get(name).unwrap());
        assert_eq!(c.len(), f.len());
        let range = f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let worst = c
            .iter()
            .zip(&f)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(
            worst <= 5e-4 * range,
            "{name}: {:e} of its range",
            worst / range
        );
    }
}

#[test]
fn a_chattering_run_stops_naming_the_relation() {
    // more events within the window than allowed: the run stops, returns
    // what it computed, and names the relation that crossed last
    let opts = hydro::prelude::SimOptions {
        chatter_events: 3,
        chatter_window: 10.0,
        ..hardstop::options(6.0)
    };
    let err = hydro::prelude::simulate(hardstop::circuit().build().unwrap(), &opts).unwrap_err();
    assert!(
        err.reason
            .starts_with("chattering: 4 events within 1e1 s, the last of `mode")
            && err.reason.ends_with("` of `stop` (TranslationalHardStop)"),
        "{}",
        err.reason
    );
    assert_eq!(err.partial.stats.roots, 4);
    assert!(
        err.partial
            .time
            .last()
            .is_some_and(|t| *t > 0.1 && *t <= err.t)
    );
}
