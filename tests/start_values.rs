//! Start values and their priorities: a high-priority start value on an
//! algebraic unknown is honoured by solving for a low-priority state
//! instead; one that the circuit's constraints override is reported.

mod common;

use hydro::component;
use hydro::core::dae::{Ida, InitMode, Options};
use hydro::prelude::*;

component! {
    /// A linear spring whose start is declared by its force (high
    /// priority), not by its stretch (not a library block).
    pub ForceSpring {
        nodes {
            /// Rod.
            R: Translational,
            /// Case.
            C: Translational,
        }
        parameters {
            /// Stiffness.
            k: 1000.0 "N/m",
            /// Initial force.
            f0: 10.0 "N",
        }
        variables {
            /// Stretch.
            x: 0.0 "m",
            /// Force from R to C.
            f: f0 "N" high,
        }
        branches { f: R.f -> C.f; }
        equations {
            der(x) == R.v - C.v;
            f == k * x;
        }
    }
}

#[test]
fn a_high_priority_force_sets_the_spring_stretch() {
    // mass 2 kg at rest on a spring of 1000 N/m that starts at 10 N:
    // the stretch starts at f0/k and the force is f0·cos(ωt), ω = √(k/m)
    let (k, f0, m) = (1000.0, 10.0, 2.0);
    let mut c = Circuit::new();
    let spring = c.add("spring", ForceSpring::default());
    let mass = c.add("m", Mass::default().mass(m));
    let frame = c.add("frame", MechanicalTranslationalReference);
    c.connect(spring.R, mass.M);
    c.connect(spring.C, frame.R);
    let opts = SimOptions {
        t1: 0.5,
        rtol: 1e-7,
        atol: 1e-9,
        output_step: Some(1e-3),
        ..SimOptions::default()
    };
    let r = simulate(c.build().unwrap(), &opts).unwrap();
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    let (x, f) = (r.get("spring.x").unwrap(), r.get("spring.f").unwrap());
    assert!((x[0] - f0 / k).abs() < 1e-12, "stretch starts at {}", x[0]);
    assert!((f[0] - f0).abs() < 1e-9, "force starts at {}", f[0]);
    let w = (k / m).sqrt();
    let worst = r
        .time
        .iter()
        .zip(&f)
        .map(|(t, f)| (f - f0 * (w * t).cos()).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-4 * f0, "force off by {worst}");
}

#[test]
fn a_start_value_that_a_source_overrides_is_reported() {
    // the mass's velocity starts at 2 m/s (high priority) but the source
    // imposes 1 m/s: the source wins and the run says so
    let mut c = Circuit::new();
    let s = c.add("s", Source::new(Signal::Constant(1.0)));
    let vs = c.add("vs", IdealTranslationalVelocitySource::default());
    let frame = c.add("frame", MechanicalTranslationalReference);
    let mass = c.add("m", Mass::default().v0(2.0));
    c.connect_signal(s.Y, vs.S);
    c.connect(vs.C, frame.R);
    c.connect(vs.R, mass.M);
    let opts = SimOptions {
        t1: 0.1,
        ..SimOptions::default()
    };
    let r = simulate(c.build().unwrap(), &opts).unwrap();
    assert_eq!(r.get("m.v").unwrap()[0], 1.0);
    assert_eq!(r.warnings.len(), 1, "{:?}", r.warnings);
    assert!(
        r.warnings[0].contains("`m.v`") && r.warnings[0].contains("2e0 m/s requested"),
        "{}",
        r.warnings[0]
    );
}

#[test]
fn the_consistent_start_costs_the_same_on_a_second_and_on_a_century() {
    // a 1e-4 m³ chamber of pure liquid (E = 1.5e9 Pa) at 0 Pa, charged
    // from 1 MPa through 1e10 Pa·s/m³: q = 1e6/1e10 and dp/dt = E/V·q
    let (p_s, r, vol, e) = (1e6, 1e10, 1e-4, 1.5e9);
    for span in [1.0, 3.2e9] {
        let liquid = CustomHydraulicFluid::default()
            .bulk_modulus(e)
            .trapped_air(0.0);
        let (c, _) = common::rc_charge(Signal::Constant(p_s), r, vol, liquid);
        let net = c.build().unwrap();
        let p = net.names().iter().position(|n| n == "chamber.p").unwrap();
        let y0 = net.start();
        let yp0 = vec![0.0; y0.len()];
        let opts = Options {
            exact_ic_jacobian: true,
            ..Options::default()
        };
        let mut ida = Ida::new(net, 0.0, &y0, &yp0, opts).unwrap();
        ida.calc_ic(InitMode::Derivatives, 1e-3 * span).unwrap();
        let (mut y, mut yp) = (vec![0.0; y0.len()], vec![0.0; y0.len()]);
        ida.solution_at(0.0, &mut y, &mut yp);
        let by_hand = e / vol * p_s / r;
        assert!(
            (yp[p] / by_hand - 1.0).abs() < 1e-9,
            "span {span}: dp/dt {} vs {by_hand}",
            yp[p]
        );
        assert!(
            ida.stats.jacobian_evals <= 4,
            "span {span}: {:?}",
            ida.stats
        );
    }
}
