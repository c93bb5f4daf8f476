//! The electrical domain (Foundation-style elements and sources, beyond the
//! SimHydraulics manual) against the analytic solutions of RC, RL and
//! series RLC circuits; their equations are pinned as snapshots.

use hydro::core::component::Block;
use hydro::prelude::*;

fn opts(t1: f64) -> SimOptions {
    SimOptions {
        t1,
        rtol: 1e-7,
        atol: 1e-9,
        output_step: Some(t1 / 500.0),
        ..SimOptions::default()
    }
}

/// The largest |computed − exact| over the output points.
fn worst(t: &[f64], y: &[f64], exact: impl Fn(f64) -> f64) -> f64 {
    t.iter()
        .zip(y)
        .map(|(t, y)| (y - exact(*t)).abs())
        .fold(0.0, f64::max)
}

/// A DC source of `v0` charging capacitor `c` (`cap`) through resistor `r`.
fn rc_circuit(v0: f64, r: f64, cap: f64) -> Circuit {
    let mut c = Circuit::new();
    let src = c.add("src", DcVoltageSource::default().v0(v0));
    let res = c.add("r", Resistor::default().resistance(r));
    let cp = c.add("c", Capacitor::default().capacitance(cap));
    let gnd = c.add("gnd", ElectricalReference);
    c.connect(src.P, res.P);
    c.connect(res.N, cp.P);
    c.connect(cp.N, gnd.A);
    c.connect(src.N, gnd.A);
    c
}

#[test]
fn the_stop_time_is_an_output_whatever_the_output_step() {
    // outputs every 0.3 ms of a 1 ms RC charge (RC = 1 ms): 0, 0.3, 0.6,
    // 0.9 ms, and the stop time, which the step does not reach
    let o = SimOptions {
        output_step: Some(3e-4),
        ..opts(1e-3)
    };
    let out = simulate(rc_circuit(10.0, 1e3, 1e-6).build().unwrap(), &o).unwrap();
    let want = [0.0, 3e-4, 6e-4, 9e-4, 1e-3];
    assert_eq!(out.time.len(), want.len(), "{:?}", out.time);
    for (t, w) in out.time.iter().zip(want) {
        assert!((t - w).abs() < 1e-15, "{:?}", out.time);
    }
    let v = out.get("c.v").unwrap();
    let exact = 10.0 * (1.0 - (-1.0f64).exp());
    assert!((v[4] - exact).abs() < 1e-5, "{} vs {exact}", v[4]);
}

#[test]
fn output_times_are_multiples_of_the_output_step() {
    // 800 outputs every 5 µs of a 4 ms run: the k-th at k·5 µs to the
    // bit, the last at the stop time (a running sum of the step ended the
    // run at 3.999999999999921 ms, as the Graetz demo's at 3.999999999999937 s)
    let o = SimOptions {
        output_step: Some(5e-6),
        ..opts(4e-3)
    };
    let out = simulate(rc_circuit(10.0, 1e3, 1e-6).build().unwrap(), &o).unwrap();
    assert_eq!(out.time.len(), 801);
    for (k, t) in out.time.iter().enumerate() {
        assert_eq!(*t, k as f64 * 5e-6, "output {k}");
    }
    assert_eq!(out.time.last(), Some(&4e-3));
}

#[test]
fn an_rc_circuit_charges_as_one_minus_an_exponential() {
    // 10 V through 1 kOhm into 1 uF: v_C = V0 (1 - exp(-t/RC)), RC = 1 ms
    let (v0, r, cap) = (10.0, 1e3, 1e-6);
    let out = simulate(rc_circuit(v0, r, cap).build().unwrap(), &opts(5e-3)).unwrap();
    let tau = r * cap;
    let v = out.get("c.v").unwrap();
    let e = worst(&out.time, &v, |t| v0 * (1.0 - (-t / tau).exp()));
    assert!(e < 1e-4 * v0, "capacitor voltage off by {e} V");
    // the source delivers the current: negative from P to N through it
    let i = out.get("src.i").unwrap();
    let e = worst(&out.time, &i, |t| -v0 / r * (-t / tau).exp());
    assert!(e < 1e-4 * v0 / r, "source current off by {e} A");
}

#[test]
fn the_rc_charge_at_each_highest_order_meets_its_closed_form() {
    // the charge of an_rc_circuit_charges_as_one_minus_an_exponential with
    // the BDF formulas capped at each order (SimOptions::max_order): every
    // run within that test's bound of V0 (1 - exp(-t/RC)), and each lower
    // cap costs more steps, the local error of order k being of
    // h^(k+1) y^(k+1) (at rtol 1e-7: 11,591 steps at order 1, 99 at 5)
    let (v0, r, cap) = (10.0, 1e3, 1e-6);
    let tau = r * cap;
    let mut steps = Vec::new();
    for max_order in 1..=5 {
        let o = SimOptions {
            max_order,
            ..opts(5e-3)
        };
        let out = simulate(rc_circuit(v0, r, cap).build().unwrap(), &o).unwrap();
        let v = out.get("c.v").unwrap();
        let e = worst(&out.time, &v, |t| v0 * (1.0 - (-t / tau).exp()));
        assert!(e < 1e-4 * v0, "order {max_order}: off by {e} V");
        steps.push(out.stats.steps);
    }
    assert!(steps.windows(2).all(|w| w[0] > w[1]), "{steps:?}");
    assert!(
        steps[0] > 10 * steps[4],
        "steps by highest order: {steps:?}"
    );
}

#[test]
fn an_inductor_current_decays_through_a_resistor() {
    // 2 A at t = 0 in 10 mH closed by 5 Ohm: i = i0 exp(-R t / L)
    let (i0, l, r) = (2.0, 10e-3, 5.0);
    let mut c = Circuit::new();
    let ind = c.add("l", Inductor::default().inductance(l).i0(i0));
    let res = c.add("r", Resistor::default().resistance(r));
    let gnd = c.add("gnd", ElectricalReference);
    c.connect(ind.N, res.P);
    c.connect(res.N, ind.P);
    c.connect(ind.P, gnd.A);
    let out = simulate(c.build().unwrap(), &opts(10e-3)).unwrap();
    let i = out.get("l.i").unwrap();
    let e = worst(&out.time, &i, |t| i0 * (-r * t / l).exp());
    assert!(e < 1e-4 * i0, "inductor current off by {e} A");
}

#[test]
fn a_series_rlc_circuit_rings_as_its_analytic_step_response() {
    // 10 V step on 10 Ohm, 10 mH, 100 uF in series: w0 = 1000 rad/s,
    // alpha = R/2L = 500 1/s (damping ratio 0.5), wd = sqrt(w0^2 - alpha^2);
    // v_C = V0 (1 - exp(-alpha t)(cos wd t + alpha/wd sin wd t)),
    // i = V0/(L wd) exp(-alpha t) sin wd t
    let (v0, r, l, cap) = (10.0, 10.0, 10e-3, 100e-6);
    let mut c = Circuit::new();
    let src = c.add("src", DcVoltageSource::default().v0(v0));
    let res = c.add("r", Resistor::default().resistance(r));
    let ind = c.add("l", Inductor::default().inductance(l));
    let cp = c.add("c", Capacitor::default().capacitance(cap));
    let gnd = c.add("gnd", ElectricalReference);
    c.connect(src.P, res.P);
    c.connect(res.N, ind.P);
    c.connect(ind.N, cp.P);
    c.connect(cp.N, gnd.A);
    c.connect(src.N, gnd.A);
    let out = simulate(c.build().unwrap(), &opts(20e-3)).unwrap();
    let (w0, alpha) = (1.0 / (l * cap).sqrt(), r / (2.0 * l));
    let wd = (w0 * w0 - alpha * alpha).sqrt();
    let v = out.get("c.v").unwrap();
    let e = worst(&out.time, &v, |t| {
        v0 * (1.0 - (-alpha * t).exp() * ((wd * t).cos() + alpha / wd * (wd * t).sin()))
    });
    assert!(e < 1e-4 * v0, "capacitor voltage off by {e} V");
    let i = out.get("l.i").unwrap();
    let e = worst(&out.time, &i, |t| {
        v0 / (l * wd) * (-alpha * t).exp() * (wd * t).sin()
    });
    assert!(e < 1e-4 * v0 / (l * wd), "loop current off by {e} A");
}

#[test]
fn controlled_and_dc_current_sources_charge_a_parallel_rc() {
    // 3 mA (as a signal, and as a DC source) into 2 kOhm parallel 1 uF:
    // v = I R (1 - exp(-t/RC))
    for controlled in [true, false] {
        let (i0, r, cap) = (3e-3, 2e3, 1e-6);
        let mut c = Circuit::new();
        let gnd = c.add("gnd", ElectricalReference);
        let (p, n) = if controlled {
            let s = c.add("s", Source::new(Signal::Constant(i0)));
            let src = c.add("src", ControlledCurrentSource::default());
            c.connect_signal(s.Y, src.I);
            (src.P, src.N)
        } else {
            let src = c.add("src", DcCurrentSource::default().i0(i0));
            (src.P, src.N)
        };
        let res = c.add("r", Resistor::default().resistance(r));
        let cp = c.add("c", Capacitor::default().capacitance(cap));
        // the source drives its current from P to N through itself: into
        // the top node from N
        c.connect(p, gnd.A);
        c.connect(n, res.P);
        c.connect(n, cp.P);
        c.connect(res.N, gnd.A);
        c.connect(cp.N, gnd.A);
        let out = simulate(c.build().unwrap(), &opts(10e-3)).unwrap();
        let v = out.get("c.v").unwrap();
        let e = worst(&out.time, &v, |t| i0 * r * (1.0 - (-t / (r * cap)).exp()));
        assert!(
            e < 1e-4 * i0 * r,
            "controlled {controlled}: voltage off by {e} V"
        );
    }
}

#[test]
fn a_controlled_voltage_source_follows_its_signal() {
    let mut c = Circuit::new();
    let s = c.add("s", Source::new(Signal::Constant(5.0)));
    let src = c.add("src", ControlledVoltageSource::default());
    let res = c.add("r", Resistor::default().resistance(100.0));
    let gnd = c.add("gnd", ElectricalReference);
    c.connect_signal(s.Y, src.V);
    c.connect(src.P, res.P);
    c.connect(res.N, gnd.A);
    c.connect(src.N, gnd.A);
    let out = simulate(c.build().unwrap(), &opts(1e-3)).unwrap();
    let i = out.get("r.i").unwrap();
    assert!(i.iter().all(|i| (i - 0.05).abs() < 1e-12), "{i:?}");
}

#[test]
fn a_floating_electrical_loop_names_what_nothing_fixes() {
    // no Electrical Reference: the voltages are not fixed
    let mut c = Circuit::new();
    let src = c.add("src", DcVoltageSource::default());
    let res = c.add("r", Resistor::default());
    c.connect(src.P, res.P);
    c.connect(res.N, src.N);
    let err = match c.build() {
        Err(e) => e.to_string(),
        Ok(net) => match simulate(net, &opts(1e-3)) {
            Err(e) => e.to_string(),
            Ok(_) => panic!("a floating loop simulated"),
        },
    };
    // the singular matrix's diagnostic names the two node voltages no
    // reference fixes, and the missing block
    assert!(
        err.contains("nothing fixes `src.P.v`, `src.N.v`") && err.contains("Electrical Reference"),
        "{err}"
    );
}

#[test]
fn electrical_block_equations() {
    let blocks: [(&str, Box<dyn Block>); 7] = [
        ("resistor", Box::new(Resistor::default())),
        ("capacitor", Box::new(Capacitor::default())),
        ("inductor", Box::new(Inductor::default())),
        ("dc_voltage_source", Box::new(DcVoltageSource::default())),
        ("dc_current_source", Box::new(DcCurrentSource::default())),
        (
            "controlled_voltage_source",
            Box::new(ControlledVoltageSource::default()),
        ),
        (
            "controlled_current_source",
            Box::new(ControlledCurrentSource::default()),
        ),
    ];
    for (name, b) in blocks {
        insta::with_settings!({ snapshot_suffix => name, prepend_module_to_snapshot => false }, {
            insta::assert_snapshot!("electrical", b.info().equations_text);
        });
    }
}
