//! Alias elimination: equations `a − b = 0` between unknowns are solved when
//! the circuit is built; the names stay addressable.

use hydro::prelude::*;

/// A force F on two masses rigidly joined at one node, from rest.
fn two_masses(force: f64, m1: f64, m2: f64) -> Circuit {
    let mut c = Circuit::new();
    let s = c.add("F", Source::new(Signal::Constant(force)));
    let fs = c.add("fs", IdealForceSource::default());
    let frame = c.add("frame", MechanicalTranslationalReference);
    let a = c.add("m1", Mass::default().mass(m1));
    let b = c.add("m2", Mass::default().mass(m2));
    c.connect_signal(s.Y, fs.S);
    c.connect(fs.C, frame.R);
    c.connect(fs.R, a.M);
    c.connect(a.M, b.M);
    c
}

#[test]
fn two_masses_on_one_node_are_one_state() {
    let net = two_masses(3.0, 1.0, 2.0).build().unwrap();
    // without elimination their equal velocities would make the circuit index two
    assert!(!net.high_index());
    assert_eq!(net.index_reduction(), None);
    let names = net.names();
    assert!(names.iter().any(|n| n == "m1.v"), "{names:?}");
    assert!(
        !names.iter().any(|n| n == "m2.v" || n.ends_with(".M.v")),
        "{names:?}"
    );
    let opts = SimOptions {
        t1: 1.0,
        rtol: 1e-8,
        atol: 1e-10,
        output_step: Some(0.1),
        ..SimOptions::default()
    };
    let r = simulate(net, &opts).unwrap();
    // a = F/(m1 + m2) = 1 m/s²; every alias of the velocity reads the same series
    for name in ["m1.v", "m2.v", "m1.M.v", "m2.M.v", "fs.R.v"] {
        let v = r.get(name).unwrap_or_else(|| panic!("no series {name}"));
        for (t, v) in r.time.iter().zip(&v) {
            assert!((v - t).abs() < 1e-6, "{name} at {t}: {v}");
        }
    }
    let (f1, f2) = (r.get("m1.f").unwrap(), r.get("m2.f").unwrap());
    assert!((f1.last().unwrap() - 1.0).abs() < 1e-6 && (f2.last().unwrap() - 2.0).abs() < 1e-6);
}

#[test]
fn a_start_value_reaches_the_port_the_variable_is_an_alias_of() {
    // a 1 kg mass at 0.5 m/s (high priority) on a damper of 1 N·s/m: the
    // port's velocity (eliminated into the mass's) starts at 0.5 and decays
    // as 0.5·e^(−t)
    let mut c = Circuit::new();
    let frame = c.add("frame", MechanicalTranslationalReference);
    let m = c.add("m", Mass::default().v0(0.5));
    let d = c.add("d", TranslationalDamper::default().d(1.0));
    c.connect(m.M, d.R);
    c.connect(d.C, frame.R);
    let opts = SimOptions {
        t1: 1.0,
        rtol: 1e-8,
        atol: 1e-10,
        output_step: Some(0.5),
        ..SimOptions::default()
    };
    let r = simulate(c.build().unwrap(), &opts).unwrap();
    let v = r.get("d.R.v").unwrap();
    assert!((v[0] - 0.5).abs() < 1e-12, "start {}", v[0]);
    assert!((v.last().unwrap() - 0.5 * (-1.0f64).exp()).abs() < 1e-6);
}
