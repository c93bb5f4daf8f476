//! What the solver does at a switch: a relation whose two laws agree on its
//! surface switches without a restart, one that makes the residual jump
//! restarts, and the answers stay those of the laws (checked against
//! solutions worked by hand).

mod common;
#[allow(dead_code)]
#[path = "../examples/translational_hardstop.rs"]
mod hardstop;
#[allow(dead_code)]
#[path = "../examples/long_pipeline.rs"]
mod long_pipeline;

use hydro::prelude::*;

#[test]
fn a_dead_zone_switches_without_a_restart_and_stays_exact() {
    // u = t − 2 through the dead zone (±0.5) into an integrator: the output
    // is continuous at both edges, only its slope jumps
    let mut c = Circuit::new();
    let u = c.add(
        "u",
        Source::new(Signal::Ramp {
            slope: 1.0,
            start: 0.0,
            offset: -2.0,
        }),
    );
    let dz = c.add("dz", PsDeadZone::default());
    let int = c.add("int", PsIntegrator::default());
    c.connect_signal(u.Y, dz.I);
    c.connect_signal(dz.O, int.I);
    let r = simulate(
        c.build().unwrap(),
        &SimOptions {
            t1: 4.0,
            output_step: Some(0.01),
            rtol: 1e-9,
            atol: 1e-12,
            ..SimOptions::default()
        },
    )
    .unwrap();
    assert_eq!(r.stats.roots, 2, "two mode switches");
    assert_eq!(r.stats.restarts, 0, "neither restarts");
    // x = t²/2 − 1.5t up to 1.5 s, flat to 2.5 s, then + (t − 2.5)²/2
    let x_15 = 1.5f64.powi(2) / 2.0 - 1.5 * 1.5;
    for (t, x) in r.time.iter().zip(r.get("int.O").unwrap()) {
        let exact = if *t < 1.5 {
            t * t / 2.0 - 1.5 * t
        } else if *t <= 2.5 {
            x_15
        } else {
            x_15 + (t - 2.5).powi(2) / 2.0
        };
        assert!((x - exact).abs() < 1e-7, "t {t}: {x} vs {exact}");
    }
}

#[test]
fn tube_regime_switches_along_a_line_do_not_restart() {
    let r = long_pipeline::run(10, 0.1).unwrap();
    assert!(r.stats.roots > 10, "{} crossings", r.stats.roots);
    assert_eq!(r.stats.restarts, 0);
    // the orifice at the end obeys its law at every output: q = Cd·A·√(2p/ρ)
    // in the turbulent regime (the whole run past the first wave)
    let rho = 850.0; // the Custom Hydraulic Fluid's default density
    let (p, q) = (r.get("pipe.B.p").unwrap(), r.get("orifice.q").unwrap());
    for k in 0..r.time.len() {
        if p[k] > 1e5 {
            let law = 0.7 * 0.1e-4 * (2.0 * p[k] / rho).sqrt();
            // to the corrector's tolerance (rtol 1e-4) at the steps; the
            // outputs at the roots are interpolated, to about ten times that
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
