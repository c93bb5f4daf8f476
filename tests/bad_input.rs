//! Bad input gets an error that names what is wrong, never a panic or a
//! hang: run options, signal parameters, port handles, a circuit with
//! nothing to solve, a composite's array length, the command line.

use std::io::Read;
use std::path::Path;
use std::process::{Command, Stdio};

use hydro::core::component::{Input, Port};
use hydro::core::network::BuildError;
use hydro::lib::foundation::domains::Hydraulic;
use hydro::model::ModelFile;
use hydro::prelude::*;

/// A chamber charged through an orifice from a constant source.
fn charge(level: Signal) -> Circuit {
    let mut c = Circuit::new();
    let s = c.add("level", Source::new(level));
    let src = c.add("source", IdealHydraulicPressureSource::default());
    let orifice = c.add("orifice", FixedOrifice::default());
    let chamber = c.add("chamber", ConstantVolumeChamber::default());
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", HydraulicFluid::default());
    c.connect_signal(s.Y, src.S);
    c.connect(src.T, tank.A);
    c.connect(src.P, orifice.A);
    c.connect(orifice.B, chamber.A);
    c.connect(fluid.A, chamber.A);
    c
}

#[test]
fn bad_run_options_are_refused_by_name() {
    let base = SimOptions {
        t1: 1.0,
        ..SimOptions::default()
    };
    let cases = [
        (
            SimOptions {
                output_step: Some(0.0),
                ..base.clone()
            },
            "output_step",
        ),
        (
            SimOptions {
                output_step: Some(-1e-3),
                ..base.clone()
            },
            "output_step",
        ),
        (
            SimOptions {
                output_step: Some(1e-9),
                ..base.clone()
            },
            "output_step",
        ),
        (
            SimOptions {
                output_step: Some(f64::NAN),
                ..base.clone()
            },
            "output_step",
        ),
        (
            SimOptions {
                t1: -1.0,
                ..base.clone()
            },
            "t1",
        ),
        (
            SimOptions {
                t1: f64::NAN,
                ..base.clone()
            },
            "t1",
        ),
        (
            SimOptions {
                t1: f64::INFINITY,
                ..base.clone()
            },
            "t1",
        ),
        (
            SimOptions {
                t0: f64::NAN,
                ..base.clone()
            },
            "t0",
        ),
        (
            SimOptions {
                max_step: 0.0,
                ..base.clone()
            },
            "max_step",
        ),
        (
            SimOptions {
                max_step: f64::NAN,
                ..base.clone()
            },
            "max_step",
        ),
        (
            SimOptions {
                rtol: -1e-4,
                ..base.clone()
            },
            "rtol",
        ),
        (
            SimOptions {
                chatter_events: 0,
                ..base.clone()
            },
            "chatter_events",
        ),
        (
            SimOptions {
                max_order: 0,
                ..base.clone()
            },
            "max_order",
        ),
        (
            SimOptions {
                max_order: 6,
                ..base.clone()
            },
            "max_order",
        ),
    ];
    for (opts, name) in cases {
        let net = charge(Signal::Constant(1e6)).build().unwrap();
        let err = simulate(net, &opts).unwrap_err();
        assert!(
            err.reason.contains(&format!("`{name}`")),
            "{opts:?}: {}",
            err.reason
        );
        assert!(err.partial.time.is_empty());
    }
}

#[test]
fn a_signal_that_is_not_a_number_is_refused_by_block_and_parameter() {
    for (signal, param) in [
        (Signal::Constant(f64::NAN), "value"),
        (
            Signal::Step {
                time: f64::NAN,
                before: 0.0,
                after: 1e6,
            },
            "time",
        ),
        (
            Signal::Sine {
                amplitude: 1e6,
                frequency: f64::INFINITY,
                phase: 0.0,
                bias: 0.0,
            },
            "frequency",
        ),
    ] {
        match charge(signal).build() {
            Err(BuildError::Parameters { block, errors }) => {
                assert_eq!(block, "level");
                assert_eq!(errors[0].param, param, "{errors:?}");
            }
            other => panic!("{param}: {:?}", other.err()),
        }
    }
}

#[test]
fn a_port_of_another_circuit_is_refused() {
    let mut other = Circuit::new();
    let _ = other.add("a", HydraulicReference);
    let _ = other.add("b", HydraulicReference);
    let stray = other.add("c", FixedOrifice::default());
    let mut c = Circuit::new();
    let tank = c.add("tank", HydraulicReference);
    c.connect(stray.B, tank.A);
    assert!(
        matches!(c.build(), Err(BuildError::ForeignPort(_))),
        "a handle of block #2 in a circuit of one block"
    );
}

#[test]
fn a_port_of_another_circuit_is_refused_even_where_its_indices_fit() {
    // the same blocks in the same order: every index of `other`'s handles
    // is valid in `c` too, and still names another circuit's block
    let build = || {
        let mut c = Circuit::new();
        let tank = c.add("tank", HydraulicReference);
        let orifice = c.add("orifice", FixedOrifice::default());
        let gain = c.add("gain", PsGain::default());
        (c, tank, orifice, gain)
    };
    let (_other, _, stray, stray_gain) = build();
    let (mut c, tank, orifice, _) = build();
    c.connect(stray.B, tank.A);
    c.connect(orifice.A, tank.A);
    assert!(matches!(c.build(), Err(BuildError::ForeignPort(_))));
    let (mut c, _, _, gain) = build();
    c.connect_signal(stray_gain.O, gain.I);
    match c.build() {
        Err(e @ BuildError::ForeignPort(_)) => assert_eq!(
            e.to_string(),
            "output #0 of block #2 is not a port of this circuit (a handle from another circuit?)"
        ),
        other => panic!("{:?}", other.err()),
    }
}

#[test]
fn a_circuit_with_nothing_to_solve_says_so() {
    let mut c = Circuit::new();
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", HydraulicFluid::default());
    c.connect(fluid.A, tank.A);
    let net = c.build().unwrap();
    let err = simulate(net, &SimOptions::default()).unwrap_err();
    assert!(err.reason.contains("no unknowns"), "{}", err.reason);
}

#[test]
fn an_absurd_segment_count_is_refused_without_expanding() {
    for n in [0, 100_001, i64::MAX] {
        let mut c = Circuit::new();
        let pipe = c.add("pipe", SegmentedPipeline::default().segments(n));
        let tank = c.add("tank", HydraulicReference);
        let fluid = c.add("fluid", HydraulicFluid::default());
        c.connect(pipe.A, tank.A);
        c.connect(pipe.B, tank.A);
        c.connect(fluid.A, tank.A);
        match c.build() {
            Err(BuildError::Parameters { block, errors }) => {
                assert_eq!(block, "pipe");
                assert!(
                    errors.iter().any(|e| e.param == "segments"),
                    "{n}: {errors:?}"
                );
            }
            other => panic!("{n}: {:?}", other.err()),
        }
    }
}

#[test]
fn the_command_ends_quietly_on_a_closed_pipe_and_helps_on_stdout() {
    // the JSON listing (about 120 kB) outgrows the pipe's buffer, so the
    // command is still writing when the reader goes away
    let mut child = Command::new(env!("CARGO_BIN_EXE_hydro"))
        .args(["blocks", "--json"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 16];
    child.stdout.take().unwrap().read_exact(&mut first).unwrap();
    // the reader is gone: the listing must end without a panic
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success(), "{:?}", out.status);
    assert!(
        !String::from_utf8_lossy(&out.stderr).contains("panicked"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let help = Command::new(env!("CARGO_BIN_EXE_hydro"))
        .arg("--help")
        .output()
        .unwrap();
    assert!(help.status.success());
    let help_text = String::from_utf8_lossy(&help.stdout);
    for command in ["blocks", "block", "check", "run", "sweep", "merge"] {
        assert!(help_text.contains(command), "{help_text}");
    }
    let wrong = Command::new(env!("CARGO_BIN_EXE_hydro"))
        .arg("bogus")
        .output()
        .unwrap();
    assert_eq!(wrong.status.code(), Some(2));
    // one block by name, any case; a misspelt one gets the nearest names
    let one = Command::new(env!("CARGO_BIN_EXE_hydro"))
        .args(["block", "fixed", "orifice"])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&one.stdout);
    assert!(one.status.success());
    assert!(
        text.contains("| `A` | hydraulic | Inlet. |")
            && text.contains("| `area` | 1e-4 m^2 | m^2 |")
            && text.contains("r0 = q - "),
        "{text}"
    );
    let misspelt = Command::new(env!("CARGO_BIN_EXE_hydro"))
        .args(["block", "Fixd Orifise"])
        .output()
        .unwrap();
    assert_eq!(misspelt.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&misspelt.stderr).contains("did you mean Fixed Orifice"));
}

hydro::component! {
    /// A composite that contains itself twice (not a library block): its
    /// expansion would never end, and doubles at every level.
    pub Recursive {
        nodes {
            /// Inlet.
            A: Hydraulic,
            /// Outlet.
            B: Hydraulic,
        }
        parameters {
            /// Resistance.
            r: 1e10 "Pa*s/m^3",
        }
        components {
            first: Recursive { r: r },
            second: Recursive { r: r },
            leak: LinearHydraulicResistance { resistance: r },
        }
        connections {
            connect(A, first.A);
            connect(first.B, second.A);
            connect(second.B, B);
            connect(A, leak.A);
            connect(leak.B, B);
        }
    }
}

#[test]
fn a_composite_that_contains_itself_is_refused() {
    let mut c = Circuit::new();
    let r = c.add("loop", Recursive::default());
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", HydraulicFluid::default());
    c.connect(r.A, tank.A);
    c.connect(r.B, tank.A);
    c.connect(fluid.A, tank.A);
    match c.build() {
        Err(BuildError::Parameters { block, errors }) => {
            assert_eq!(block, "loop");
            assert!(errors[0].message.contains("contains itself"), "{errors:?}");
        }
        other => panic!("{:?}", other.err()),
    }
}

#[test]
fn options_are_typed_and_a_word_that_is_none_is_refused_by_name() {
    use hydro::core::param::OptionSet;
    // a field holds one of its options and nothing else; the setter takes
    // the option or its name (any case), which give the same block
    let typed = VariableOrifice::default()
        .orientation(VariableOrificeOrientation::OpensInNegativeDirection);
    let named = VariableOrifice::default().orientation("opens in NEGATIVE direction");
    assert_eq!(typed.orientation, named.orientation);
    assert_eq!(typed.orientation.name(), "Opens in negative direction");
    assert_eq!(
        VariableOrificeOrientation::NAMES,
        ["Opens in positive direction", "Opens in negative direction"]
    );
    assert_eq!(
        VariableOrifice::default().orientation,
        VariableOrificeOrientation::OpensInPositiveDirection
    );
    assert_eq!(PsLookupTable1dMethod::Cubic.to_string(), "Cubic");
    assert_eq!(PsLookupTable1dExtrapolation::ALL.len(), 2);
    // a composite's option reaches its parts by name
    let cylinder = DoubleActingHydraulicCylinder::default()
        .orientation(DoubleActingHydraulicCylinderOrientation::ActsInNegativeDirection);
    let mut c = Circuit::new();
    let _ = c.add("cylinder", cylinder);
    assert!(
        !matches!(c.build(), Err(BuildError::Parameters { .. })),
        "the cylinder's parts take its orientation"
    );
    // a word that is no option names the parameter and the nearest option
    let mut c = Circuit::new();
    let _ = c.add("table", PsLookupTable1d::default().method("Cubik"));
    match c.build() {
        Err(BuildError::Parameters { block, errors }) => {
            assert_eq!(block, "table");
            assert_eq!(errors[0].param, "method");
            assert!(
                errors[0].message.contains("did you mean \"Cubic\""),
                "{errors:?}"
            );
        }
        other => panic!("{:?}", other.err()),
    }
}

#[test]
fn a_gas_free_chamber_drawn_below_vacuum_follows_its_law() {
    // 1e-6 m³/s drawn from 1e-4 m³ of pure liquid (E = 1.5e9 Pa): the
    // manual's law gives E at every pressure when there is no gas, so
    // p = −E·q·t/V, past −1 atm at 6.8 ms (the mixture law's r is not a
    // number there, and once made the whole modulus NaN)
    let (e, vol, q) = (1.5e9, 1e-4, 1e-6);
    let mut c = Circuit::new();
    let rate = c.add("rate", Source::new(Signal::Constant(q)));
    let pump = c.add("pump", IdealHydraulicFlowRateSource::default());
    let chamber = c.add("chamber", ConstantVolumeChamber::default().volume(vol));
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add(
        "fluid",
        CustomHydraulicFluid::default()
            .bulk_modulus(e)
            .trapped_air(0.0),
    );
    c.connect_signal(rate.Y, pump.S);
    c.connect(pump.T, chamber.A);
    c.connect(pump.P, tank.A);
    c.connect(fluid.A, chamber.A);
    let opts = SimOptions {
        t1: 0.02,
        output_step: Some(1e-3),
        ..SimOptions::default()
    };
    let r = simulate(c.build().unwrap(), &opts).unwrap();
    let p = r.get("chamber.p").unwrap();
    for (t, p) in r.time.iter().zip(&p) {
        let by_hand = -e * q * t / vol;
        assert!(
            (p - by_hand).abs() <= 1e-6 * by_hand.abs() + 1.0,
            "t {t}: {p} vs {by_hand}"
        );
    }
    assert!(p[p.len() - 1] < -2.0 * 101_325.0);
    // and the run warns that it passed absolute vacuum: within 0.1 % of
    // −1 atm at t = 0.999·101325·V/(E·q) = 6.75 ms, so at the 7 ms output
    assert!(
        r.warnings.iter().any(|w| w.contains("`chamber.p` reached")
            && w.contains("at t = 7e-3 s")
            && w.contains("absolute vacuum")),
        "{:?}",
        r.warnings
    );
}

#[test]
fn a_run_stopped_at_absolute_vacuum_names_the_pressures_there() {
    // the variable chamber rig driven at 1 m/s instead of 0.01 m/s: the
    // piston's 5 cm² draws 5e-4 m³/s from a chamber whose two 1 mm²
    // orifices pass a hundredth of that, so its pressure falls to −1 atm,
    // where the entrained gas's bulk modulus vanishes and the run stops
    let mut model = ModelFile::open(Path::new("models/variable_chamber_test_rig.toml")).unwrap();
    hydro::model::apply_setting(&mut model, "drive.amplitude=1").unwrap();
    let e = simulate(model.network().unwrap(), &model.options).unwrap_err();
    assert!(e.reason.contains("absolute vacuum"), "{}", e.reason);
    assert!(e.reason.contains("`bottom.p` = -1.0132"), "{}", e.reason);
    // what was computed up to the stop is returned, the pressure at vacuum
    let p = e.partial.get("bottom.p").unwrap();
    assert!(p[p.len() - 1] < -0.999 * 101_325.0, "{}", p[p.len() - 1]);
    assert!(e.t > 0.5, "{}", e.t);
}

#[test]
fn a_value_that_is_not_a_number_is_named() {
    // function sources are not checked ahead: one that is NaN from the
    // start is named by its output; one that turns NaN in the run by its
    // equation, with the results up to there and the solver's counters
    let nan = Signal::Function(std::sync::Arc::new(|_| f64::NAN), vec![]);
    let err = simulate(charge(nan).build().unwrap(), &SimOptions::default()).unwrap_err();
    assert!(
        err.reason.contains("`level.Y`") && err.reason.contains("NaN"),
        "{}",
        err.reason
    );
    let later = Signal::Function(
        std::sync::Arc::new(|t| if t < 0.5 { 1e6 } else { f64::NAN }),
        vec![],
    );
    let err = simulate(charge(later).build().unwrap(), &SimOptions::default()).unwrap_err();
    assert!(
        err.reason.contains("`level`") && err.reason.contains("NaN"),
        "{}",
        err.reason
    );
    assert!(err.t > 0.4 && err.t <= 0.5, "{}", err.t);
    assert!(err.partial.stats.steps > 0, "{:?}", err.partial.stats);
}

#[test]
fn a_step_that_cannot_meet_the_tolerance_names_its_largest_error() {
    // a chamber fed q = 1e-6/(0.5 - t)^2: the flow has a pole at 0.5 s,
    // where the step shrinks to the resolution of t and the error test
    // gives up; the message names the unknown with the largest error
    let mut c = Circuit::new();
    let pole = std::sync::Arc::new(|t: f64| 1e-6 / (0.5 - t).powi(2));
    let s = c.add("s", Source::new(Signal::Function(pole, vec![])));
    let src = c.add("src", IdealHydraulicFlowRateSource::default());
    let chamber = c.add("chamber", ConstantVolumeChamber::default());
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", CustomHydraulicFluid::default());
    c.connect_signal(s.Y, src.S);
    c.connect(src.T, tank.A);
    c.connect(src.P, chamber.A);
    c.connect(fluid.A, chamber.A);
    let err = simulate(c.build().unwrap(), &SimOptions::default()).unwrap_err();
    assert!(
        err.reason.contains("error test failed")
            && err
                .reason
                .contains("the largest local error is in `chamber."),
        "{}",
        err.reason
    );
    assert!(err.t > 0.49 && err.t < 0.5, "{}", err.t);
    assert!(err.partial.stats.steps > 0, "{:?}", err.partial.stats);
}

#[test]
fn the_variable_orifice_checks_the_tables_its_parameterization_uses() {
    let orifice = |o: VariableOrifice| {
        let mut c = Circuit::new();
        let x = c.add("x", Source::new(Signal::Constant(1e-3)));
        let v = c.add("orifice", o);
        let tank = c.add("tank", HydraulicReference);
        let fluid = c.add("fluid", HydraulicFluid::default());
        c.connect_signal(x.Y, v.S);
        c.connect(v.A, tank.A);
        c.connect(v.B, tank.A);
        c.connect(fluid.A, tank.A);
        c.build()
    };
    let table = || VariableOrifice::default().parameterization("By area vs. opening table");
    assert!(orifice(table()).is_ok());
    // the manual: at least three values, areas positive
    let two = table().openings(vec![0.0, 1e-3]).areas(vec![1e-12, 1e-5]);
    let negative = table().areas(vec![1e-12, -4e-12, 1e-5, 1.02e-5]);
    for (o, param) in [(two, "openings"), (negative, "areas")] {
        match orifice(o) {
            Err(BuildError::Parameters { block, errors }) => {
                assert_eq!(block, "orifice");
                assert_eq!(errors[0].param, param, "{errors:?}");
            }
            other => panic!("{param}: {:?}", other.err()),
        }
    }
}

/// Adds a valve to a circuit: its two ports and its command input.
type AddValve = dyn Fn(&mut Circuit) -> (Port<Hydraulic>, Port<Hydraulic>, Input);

#[test]
fn valve_constraints_of_the_manual_are_refused_by_the_valves_name() {
    let build = |add: &AddValve| {
        let mut c = Circuit::new();
        let (a, b, s) = add(&mut c);
        let x = c.add("x", Source::new(Signal::Constant(1e-3)));
        let tank = c.add("tank", HydraulicReference);
        let fluid = c.add("fluid", HydraulicFluid::default());
        c.connect_signal(x.Y, s);
        c.connect(a, tank.A);
        c.connect(b, tank.A);
        c.connect(fluid.A, tank.A);
        c.build()
    };
    let cases: [(&str, &str, &AddValve); 3] = [
        ("valve", "area_max", &|c| {
            let v = c.add("valve", TwoWayDirectionalValve::default().area_max(-5e-5));
            (v.A, v.B, v.S)
        }),
        ("needle", "x0", &|c| {
            let v = c.add("needle", NeedleValve::default().x0(-1e-4));
            (v.A, v.B, v.S)
        }),
        ("poppet", "x0", &|c| {
            let v = c.add("poppet", PoppetValve::default().x0(-1e-4));
            (v.A, v.B, v.S)
        }),
    ];
    for (name, param, add) in cases {
        match build(add) {
            Err(BuildError::Parameters { block, errors }) => {
                assert_eq!(block, name);
                assert_eq!(errors[0].param, param, "{errors:?}");
            }
            other => panic!("{name}: {:?}", other.err()),
        }
    }
}

#[test]
fn a_loop_without_a_reference_names_the_pressures_nothing_fixes() {
    // a pressure source pushing through an orifice back into its own
    // return: every pressure is known only relative to the others
    let mut c = Circuit::new();
    let level = c.add("level", Source::new(Signal::Constant(1e6)));
    let src = c.add("source", IdealHydraulicPressureSource::default());
    let orifice = c.add("orifice", FixedOrifice::default());
    let fluid = c.add("fluid", HydraulicFluid::default());
    c.connect_signal(level.Y, src.S);
    c.connect(src.P, orifice.A);
    c.connect(orifice.B, src.T);
    c.connect(fluid.A, orifice.A);
    let e = simulate(c.build().unwrap(), &SimOptions::default()).unwrap_err();
    let msg = e.to_string();
    assert!(msg.contains("nothing fixes"), "{msg}");
    assert!(
        msg.contains("source.P.p") || msg.contains("orifice.A.p"),
        "{msg}"
    );
    assert!(msg.contains("Hydraulic Reference"), "{msg}");
}

/// A chamber of `volume` fed 1 l/min with nowhere to go, run for 0.2 s.
fn fed_chamber(volume: (f64, &str)) -> hydro::core::results::Results {
    let mut c = Circuit::new();
    let flow = c.add("feed", Source::new(Signal::Constant(1e-3 / 60.0)));
    let pump = c.add("pump", IdealHydraulicFlowRateSource::default());
    let chamber = c.add("chamber", ConstantVolumeChamber::default().volume(volume));
    let fluid = c.add("fluid", CustomHydraulicFluid::default().trapped_air(0.0));
    let ground = c.add("ground", HydraulicReference);
    c.connect_signal(flow.Y, pump.S);
    c.connect(pump.T, ground.A);
    c.connect(pump.P, chamber.A);
    c.connect(fluid.A, chamber.A);
    let opts = SimOptions {
        t1: 0.2,
        ..SimOptions::default()
    };
    simulate(c.build().unwrap(), &opts).unwrap()
}

#[test]
fn a_runaway_pressure_is_reported() {
    // 1 cm^3 of oil fed 1 l/min: dp/dt = E·q/V, about 1.3e10 Pa/s with the
    // fluid's 8e8 Pa, past 1e9 Pa within 0.1 s
    let r = fed_chamber((1.0, "cm^3"));
    let p = r.get("chamber.p").unwrap();
    // the run itself is right: p = E·q·t/V
    let expected = 8e8 * (1e-3 / 60.0) * 0.2 / 1e-6;
    assert!((p[p.len() - 1] - expected).abs() < 1e-3 * expected, "{p:?}");
    assert!(
        r.warnings
            .iter()
            .any(|w| w.contains("`chamber.p` reached") && w.contains("beyond")),
        "{:?}",
        r.warnings
    );
    // an ordinary run warns of nothing
    let r = fed_chamber((1.0, "l"));
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
}

#[test]
fn a_runaway_warning_gives_the_first_value_past_the_limit_and_its_time() {
    // p = E·q·t/V passes 1e9 Pa at t = 1e9·V/(E·q) = 0.075 s; the warning
    // names the first recorded point beyond it, within one step of that
    let r = fed_chamber((1.0, "cm^3"));
    let (p, t) = (r.get("chamber.p").unwrap(), &r.time);
    let k = p.iter().position(|v| v.abs() > 1e9).unwrap();
    assert!((t[k] - 0.075).abs() <= t[k] - t[k - 1], "{} vs 0.075", t[k]);
    let w = r
        .warnings
        .iter()
        .find(|w| w.contains("`chamber.p`"))
        .unwrap();
    assert!(w.contains(&format!("{:.3e} Pa", p[k])), "{w}");
    assert!(w.contains(&format!("t = {:e} s", t[k])), "{w}");
}

#[test]
fn a_signal_source_whose_output_goes_nowhere_is_a_warning() {
    // a source wired to nothing: the run goes on, and says so; a block
    // fed by the circuit (a gain, a sensor) may be read from the results
    // alone, so it is no mistake
    let mut c = charge(Signal::Constant(1e6));
    let _ = c.add("spare", Source::new(Signal::Constant(2.0)));
    let gain = c.add("gain", PsGain::default());
    let level = c.add("level2", Source::new(Signal::Constant(3.0)));
    c.connect_signal(level.Y, gain.I);
    let net = c.build().unwrap();
    assert_eq!(
        net.warnings(),
        ["`spare.Y` connected to nothing: source `spare` has no effect on the circuit"]
    );
    let r = simulate(net, &SimOptions::default()).unwrap();
    assert_eq!(r.warnings.len(), 1, "{:?}", r.warnings);
    let r = simulate(
        charge(Signal::Constant(1e6)).build().unwrap(),
        &SimOptions::default(),
    )
    .unwrap();
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
}

#[test]
fn every_mistake_of_a_circuit_is_reported_at_once() {
    // a refused parameter, a duplicate name, then (once those are mended)
    // two unconnected ports and an input without a source: each stage
    // reports all of its mistakes, as the compiler does
    let mut c = charge(Signal::Constant(1e6));
    let _ = c.add("orifice", FixedOrifice::default());
    let _ = c.add("bad", FixedOrifice::default().area(-1.0));
    let err = c.build().err().expect("refused");
    let kinds: Vec<String> = err.mistakes().iter().map(|e| e.to_string()).collect();
    assert_eq!(kinds.len(), 2, "{err}");
    assert!(matches!(err.mistakes()[0], BuildError::DuplicateName(n) if n == "orifice"));
    assert!(matches!(err.mistakes()[1], BuildError::Parameters { block, .. } if block == "bad"));
    assert!(err.to_string().starts_with("2 mistakes:"), "{err}");
    let mut c = charge(Signal::Constant(1e6));
    let _ = c.add("loose", FixedOrifice::default());
    let _ = c.add("unfed", IdealHydraulicPressureSource::default());
    let err = c.build().err().expect("refused");
    let names: Vec<String> = err.mistakes().iter().map(|e| e.to_string()).collect();
    assert_eq!(
        names,
        [
            "port `loose.A` is not connected",
            "port `loose.B` is not connected",
            "port `unfed.P` is not connected",
            "port `unfed.T` is not connected",
            "signal input `unfed.S` has no source",
        ],
        "{err}"
    );
}
