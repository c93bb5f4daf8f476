//! Physical-signal blocks against their definitions, evaluated by hand.

mod common;

use hydro::core::results::Results;
use hydro::prelude::*;

/// Runs `block` (one input `I`) driven by `signal` and returns the results.
fn run_siso<C: hydro::core::component::Component>(
    block: C,
    signal: Signal,
    wire: impl Fn(&mut Circuit, hydro::core::component::Output, &C::Ports),
    t1: f64,
) -> Results {
    let mut c = Circuit::new();
    let s = c.add("u", Source::new(signal));
    let b = c.add("b", block);
    wire(&mut c, s.Y, &b);
    simulate(
        c.build().unwrap(),
        &SimOptions {
            t1,
            output_step: Some(t1 / 100.0),
            rtol: 1e-8,
            atol: 1e-10,
            ..SimOptions::default()
        },
    )
    .unwrap()
}

fn ramp() -> Signal {
    Signal::Ramp {
        slope: 1.0,
        start: 0.0,
        offset: -2.0,
    }
}

#[test]
fn ps_gain_scales_its_input() {
    let r = run_siso(
        PsGain::default().gain(-3.0),
        ramp(),
        |c, y, b| c.connect_signal(y, b.I),
        4.0,
    );
    for (t, o) in r.time.iter().zip(r.get("b.O").unwrap()) {
        assert!((o - (-3.0 * (t - 2.0))).abs() < 1e-9);
    }
}

#[test]
fn ps_dead_zone_and_saturation_follow_their_regions() {
    let dz = run_siso(
        PsDeadZone::default(),
        ramp(),
        |c, y, b| c.connect_signal(y, b.I),
        4.0,
    );
    let sat = run_siso(
        PsSaturation::default(),
        ramp(),
        |c, y, b| c.connect_signal(y, b.I),
        4.0,
    );
    for k in 0..dz.time.len() {
        let u = dz.time[k] - 2.0;
        let want_dz = if u >= 0.5 {
            u - 0.5
        } else if u <= -0.5 {
            u + 0.5
        } else {
            0.0
        };
        assert!(
            (dz.get("b.O").unwrap()[k] - want_dz).abs() < 1e-9,
            "dead zone at u = {u}"
        );
        let want_sat = u.clamp(-0.5, 0.5);
        assert!(
            (sat.get("b.O").unwrap()[k] - want_sat).abs() < 1e-9,
            "saturation at u = {u}"
        );
    }
    assert!(
        dz.stats.roots >= 2 && sat.stats.roots >= 2,
        "limits are events"
    );
}

#[test]
fn ps_integrator_integrates_a_sine() {
    let sine = Signal::Sine {
        amplitude: 2.0,
        frequency: 0.5,
        phase: 0.0,
        bias: 0.0,
    };
    let r = run_siso(
        PsIntegrator::default().y0(1.0),
        sine,
        |c, y, b| c.connect_signal(y, b.I),
        3.0,
    );
    let w = std::f64::consts::PI;
    for (t, o) in r.time.iter().zip(r.get("b.O").unwrap()) {
        let exact = 1.0 + 2.0 / w * (1.0 - (w * t).cos());
        assert!((o - exact).abs() < 1e-6, "t {t}: {o} vs {exact}");
    }
}

#[test]
fn ps_lookup_table_interpolates_and_extrapolates() {
    let r = run_siso(
        PsLookupTable1d::default(),
        Signal::Ramp {
            slope: 1.0,
            start: 0.0,
            offset: 0.0,
        },
        |c, y, b| c.connect_signal(y, b.I),
        6.0,
    );
    for (t, o) in r.time.iter().zip(r.get("b.O").unwrap()) {
        // x = 1..5, y = x²: linear between integers, end segments' slopes 3 and 9 outside
        let want = if *t < 1.0 {
            1.0 - 3.0 * (1.0 - t)
        } else if *t > 5.0 {
            25.0 + 9.0 * (t - 5.0)
        } else {
            let k = t.floor().min(4.0);
            k * k + (t - k) * (2.0 * k + 1.0)
        };
        // breakpoints are not events: steps may span a kink, so allow the tolerance
        assert!(
            (o - want).abs() < 1e-6 * (1.0 + want.abs()),
            "t {t}: {o} vs {want}"
        );
    }
}

#[test]
fn ps_arithmetic_blocks_combine_two_inputs() {
    let mut c = Circuit::new();
    let a = c.add("a", Source::new(Signal::Constant(6.0)));
    let b = c.add("b", Source::new(Signal::Constant(1.5)));
    let add = c.add("add", PsAdd::default());
    let sub = c.add("sub", PsSubtract::default());
    let mul = c.add("mul", PsProduct::default());
    let div = c.add("div", PsDivide::default());
    c.connect_signal(a.Y, add.I1);
    c.connect_signal(b.Y, add.I2);
    c.connect_signal(a.Y, sub.I1);
    c.connect_signal(b.Y, sub.I2);
    c.connect_signal(a.Y, mul.I1);
    c.connect_signal(b.Y, mul.I2);
    c.connect_signal(a.Y, div.I1);
    c.connect_signal(b.Y, div.I2);
    let r = common::run(c, 0.1);
    let last = |n: &str| *r.get(n).unwrap().last().unwrap();
    assert_eq!(
        (last("add.O"), last("sub.O"), last("mul.O"), last("div.O")),
        (7.5, 4.5, 9.0, 4.0)
    );
}

#[test]
fn pulse_and_repeating_sequence_hit_their_edges() {
    let p = Signal::Pulse {
        amplitude: 2.0,
        period: 1.0,
        width: 25.0,
        delay: 0.5,
    };
    assert_eq!(p.value(0.4), 0.0);
    assert_eq!(p.value(0.5), 2.0);
    assert_eq!(p.value(0.76), 0.0);
    assert_eq!(p.discontinuities(0.0, 2.0), vec![0.5, 0.75, 1.5, 1.75]);
    let rs = Signal::Repeating {
        times: vec![0.0, 1.0, 2.0],
        values: vec![0.0, 4.0, 0.0],
    };
    assert_eq!(rs.value(0.5), 2.0);
    assert_eq!(rs.value(2.5), 2.0);
    assert_eq!(rs.value(3.25), 3.0);
    assert!(
        Signal::Repeating {
            times: vec![0.5, 1.0],
            values: vec![0.0, 1.0]
        }
        .validate()
        .is_err()
    );
    assert!(
        Signal::Pulse {
            amplitude: 1.0,
            period: 0.0,
            width: 50.0,
            delay: 0.0
        }
        .validate()
        .is_err()
    );
}

#[test]
fn pulse_through_gain_is_exact_across_restarts() {
    let pulse = Signal::Pulse {
        amplitude: 1.0,
        period: 0.5,
        width: 30.0,
        delay: 0.1,
    };
    let r = run_siso(
        PsGain::default().gain(-1.5),
        pulse.clone(),
        |c, y, b| c.connect_signal(y, b.I),
        2.0,
    );
    for (t, o) in r.time.iter().zip(r.get("b.O").unwrap()) {
        // output samples sit on the grid and on restarts (post-edge values)
        let on_edge = pulse
            .discontinuities(0.0, 2.0)
            .iter()
            .any(|e| (e - t).abs() < 1e-9);
        if !on_edge {
            assert_eq!(o, -1.5 * pulse.value(*t), "t {t}");
        }
    }
}

#[test]
fn results_write_csv_with_units_and_plots_as_png_and_svg() {
    let r = run_siso(
        PsGain::default().gain(2.0),
        ramp(),
        |c, y, b| c.connect_signal(y, b.I),
        1.0,
    );
    let csv = r.to_csv(&["u.Y", "b.O"]).unwrap();
    assert!(csv.starts_with("time [s],u.Y [1],b.O [1]\n"));
    assert_eq!(csv.lines().count(), r.time.len() + 1);
    assert!(
        r.to_csv(&["nothing"])
            .unwrap_err()
            .contains("no signal `nothing`")
    );
    let dir = std::env::temp_dir().join(format!("hydro-plot-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let y = r.get("b.O").unwrap();
    for name in ["p.png", "p.svg"] {
        let path = dir.join(name);
        hydro::core::plot::plot(
            &path,
            &[hydro::core::plot::Panel {
                title: "gain",
                x_label: "time [s]",
                y_label: "y [1]",
                series: vec![hydro::core::plot::Series::new("y", &r.time, &y)],
            }],
        )
        .unwrap();
        let bytes = std::fs::read(&path).unwrap();
        if name.ends_with("png") {
            assert_eq!(&bytes[..4], b"\x89PNG");
        } else {
            let text = String::from_utf8(bytes).unwrap();
            assert!(text.contains("<svg") && text.contains("time [s]"));
        }
    }
}

#[test]
fn simulink_ps_converters_convert_units_both_ways() {
    let mut c = Circuit::new();
    let s = c.add("speed", Source::new(Signal::Constant(60.0)));
    let to_ps = c.add("to_ps", SimulinkPsConverter::default().unit("rpm"));
    let back = c.add("back", PsSimulinkConverter::default().unit("rev/s"));
    let temp = c.add("temp", Source::new(Signal::Constant(75.0)));
    let kelvin = c.add("kelvin", SimulinkPsConverter::default().unit("degC"));
    c.connect_signal(s.Y, to_ps.I);
    c.connect_signal(to_ps.O, back.I);
    c.connect_signal(temp.Y, kelvin.I);
    let r = common::run(c, 0.1);
    let last = |n: &str| *r.get(n).unwrap().last().unwrap();
    assert!((last("to_ps.O") - 2.0 * std::f64::consts::PI).abs() < 1e-12);
    assert!((last("back.O") - 1.0).abs() < 1e-12);
    assert!((last("kelvin.O") - 348.15).abs() < 1e-12);
    let mut bad = Circuit::new();
    let s = bad.add("s", Source::new(Signal::Constant(1.0)));
    let conv = bad.add("conv", SimulinkPsConverter::default().unit("furlong"));
    bad.connect_signal(s.Y, conv.I);
    let e = bad.build().err().unwrap().to_string();
    assert!(
        e.contains("`conv`") && e.contains("unknown unit `furlong`"),
        "{e}"
    );
}

#[test]
fn integrated_dead_zone_follows_its_piecewise_exact_solution() {
    // u = t − 2 through the dead zone into an integrator: x' = dz(u) switches
    // at u = ±0.5 (events); x = −((0.5 − (t−2))²)/2 + ... derived piecewise:
    // for t < 1.5: x = ∫₀ᵗ (τ − 1.5) dτ = t²/2 − 1.5t; flat on [1.5, 2.5]; then + (t − 2.5)²/2.
    let mut c = Circuit::new();
    let u = c.add("u", Source::new(ramp()));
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
    for (t, x) in r.time.iter().zip(r.get("int.O").unwrap()) {
        let x_15 = 1.5f64.powi(2) / 2.0 - 1.5 * 1.5;
        let exact = if *t < 1.5 {
            t * t / 2.0 - 1.5 * t
        } else if *t <= 2.5 {
            x_15
        } else {
            x_15 + (t - 2.5).powi(2) / 2.0
        };
        assert!((x - exact).abs() < 1e-7, "t {t}: {x} vs {exact}");
    }
    assert_eq!(r.stats.roots, 2, "two mode switches");
    assert_eq!(
        r.stats.restarts, 0,
        "neither restarts: the output is continuous"
    );
}
