//! Circuit files: the same circuit from a file and in Rust gives the same
//! results; every mistake of a file is reported at once, with its place.

use std::path::Path;

use hydro::core::dae::{ErrorTest, FirstStep, OrderRise};
use hydro::model::ModelFile;
use hydro::prelude::*;

#[allow(dead_code)]
#[path = "../examples/constant_chamber_test_rig.rs"]
mod rig;

#[allow(dead_code)]
#[path = "../examples/power_unit_pressure_red_valve.rs"]
mod prv;

fn from_file(path: &str) -> (ModelFile, hydro::core::results::Results) {
    let model = ModelFile::open(Path::new(path)).unwrap_or_else(|d| panic!("{d}"));
    let net = model.network().unwrap();
    let r = simulate(net, &model.options).unwrap();
    (model, r)
}

/// Every series the Rust circuit records is the same, bit for bit, in the
/// file's run: same blocks, same order, same options.
fn assert_identical(a: &hydro::core::results::Results, b: &hydro::core::results::Results) {
    assert_eq!(a.time, b.time);
    assert_eq!(a.names(), b.names());
    for n in a.names() {
        assert_eq!(a.get(n), b.get(n), "{n}");
    }
    assert_eq!(a.stats.steps, b.stats.steps);
}

#[test]
fn the_chamber_rig_file_is_the_rust_rig() {
    let (_, file) = from_file("models/constant_chamber_test_rig.toml");
    assert_identical(&file, &rig::run(true, 0.005).unwrap());
}

#[test]
fn a_setting_changes_the_regime_as_the_rust_parameter_does() {
    let mut model = ModelFile::open(Path::new("models/constant_chamber_test_rig.toml")).unwrap();
    hydro::model::apply_setting(&mut model, "chamber.wall=rigid").unwrap();
    hydro::model::apply_setting(&mut model, "fluid.trapped_air=0").unwrap();
    let r = simulate(model.network().unwrap(), &model.options).unwrap();
    assert_identical(&r, &rig::run(false, 0.0).unwrap());
    // and the rigid air-free chamber is the analytic first-order lag
    let p = r.get("chamber.A.p").unwrap();
    for (t, v) in r.time.iter().zip(&p) {
        assert!((v - rig::analytic(*t)).abs() < 50.0, "t = {t}: {v}");
    }
}

#[test]
fn a_composite_and_a_table_signal_from_a_file() {
    let (_, file) = from_file("models/power_unit_pressure_red_valve.toml");
    assert_identical(&file, &prv::run(3.0).unwrap());
}

/// The README's first circuit in Rust: a pressure step named `step` to
/// `after` Pa at 10 ms through an orifice of `area` m^2 to tank, run to `t1`.
fn orifice_circuit(
    step: &str,
    after: f64,
    area: f64,
    opts: &SimOptions,
) -> hydro::core::results::Results {
    let mut c = Circuit::new();
    let step = c.add(
        step,
        Source::new(Signal::Step {
            time: 0.01,
            before: 0.0,
            after,
        }),
    );
    let src = c.add("source", IdealHydraulicPressureSource::default());
    let orifice = c.add("orifice", FixedOrifice::default().area(area));
    let fluid = c.add("fluid", CustomHydraulicFluid::default());
    let ground = c.add("ground", HydraulicReference);
    c.connect_signal(step.Y, src.S);
    c.connect(src.P, orifice.A);
    c.connect(orifice.B, ground.A);
    c.connect(src.T, ground.A);
    c.connect(fluid.A, orifice.A);
    simulate(c.build().unwrap(), opts).unwrap()
}

#[test]
fn the_first_circuit_file_is_the_readme_circuit() {
    let (_, file) = from_file("models/first_circuit.toml");
    let opts = SimOptions {
        t1: 0.1,
        output_step: Some(1e-3),
        ..SimOptions::default()
    };
    // 0.5 cm^2, as the file writes it
    let rust = orifice_circuit("step", 5e6, 0.5e-4, &opts);
    assert_eq!(file.time, rust.time);
    for n in ["orifice.q", "orifice.A.p", "source.q"] {
        assert_eq!(file.get(n), rust.get(n), "{n}");
    }
}

const BAD: &str = r#"[simulation]
t1 = "0.1 m"
recrd = 1

[blocks.step]
signal = "stp"

[blocks.source]
block = "Ideal Hydraulic Presure Source"

[blocks.orifice]
block = "fixed orifice"
area = "0.5 cm2"
aera = 3

[blocks.valve]
block = "Variable Orifice"
model = "By Area Table"

[blocks.fluid]
block = "Custom Hydraulic Fluid"

[connections]
"step.Y" = "source.S"
"orifice.A" = "orifce.B"
"orifice.C" = "fluid.A"
"orifice.B" = "valve.S"
"#;

#[test]
fn every_mistake_at_once_with_its_place_and_the_nearest_name() {
    let d = ModelFile::parse("bad.toml", BAD).unwrap_err();
    let text = d.to_string();
    let expect = [
        "bad.toml:2:6: `t1`: cannot convert `m` to `s`",
        "bad.toml:3:1: no simulation option `recrd`; did you mean `record`?",
        "bad.toml:6:10: no signal kind `stp`; did you mean `step`?",
        "bad.toml:9:9: no block type `Ideal Hydraulic Presure Source`; did you mean `Ideal Hydraulic Pressure Source`?",
        "bad.toml:13:8: block `orifice`: `area`: unknown unit `cm2`; did you mean `cm^2`?",
        "bad.toml:14:1: block `orifice`: `aera`: no parameter `aera`; did you mean `area`?",
        "bad.toml:18:1: block `valve`: `model`: no parameter `model`; parameters are parameterization, area_max,",
        "bad.toml:25:15: no block `orifce`; did you mean `orifice`?",
        "bad.toml:26:1: block `orifice`: no port `C`; did you mean `A`?",
        "bad.toml:27:15: `orifice.B` is a hydraulic port and `valve.S` is a physical-signal input: they cannot be connected",
    ];
    for e in expect {
        assert!(text.contains(e), "missing\n  {e}\nin\n{text}");
    }
    assert_eq!(d.list.len(), expect.len(), "{text}");
}

#[test]
fn a_run_option_out_of_its_range_is_refused_at_its_value() {
    // each value well-typed but out of range: the message is the option
    // check's, the place the value's (the `[simulation]` header before)
    let file = |options: &str| {
        format!(
            "[simulation]\nt1 = 0.1\n{options}\n\
             [blocks.f]\nblock = \"Hydraulic Fluid\"\n[blocks.g]\nblock = \"Hydraulic Reference\"\n\
             [blocks.r]\nblock = \"Linear Hydraulic Resistance\"\n\
             [connections]\n\"r.A\" = \"f.A\"\n\"r.B\" = \"g.A\"\n"
        )
    };
    for (options, expect) in [
        (
            "max_order = 9",
            "bad.toml:3:13: `max_order` must be 1 to 5, not 9",
        ),
        (
            "max_steps = 0",
            "bad.toml:3:13: `max_steps` must be at least 1",
        ),
        (
            "atol = 1e-6\nrtol = -1",
            "bad.toml:4:8: `rtol` (-1e0) and `atol` (1e-6) must be",
        ),
        ("t0 = 0.2", "bad.toml:2:6: `t1` (1e-1 s) must be after `t0`"),
    ] {
        let text = ModelFile::parse("bad.toml", &file(options))
            .unwrap_err()
            .to_string();
        assert!(text.contains(expect), "{options}: {text}");
    }
}

#[test]
fn options_match_in_any_case_and_a_wrong_one_gets_the_nearest() {
    let file = |spec: &str| {
        format!(
            "[blocks.c]\nblock = \"Constant Volume Chamber\"\nspec = \"{spec}\"\n\
             [blocks.f]\nblock = \"Hydraulic Fluid\"\n[blocks.g]\nblock = \"Hydraulic Reference\"\n\
             [blocks.r]\nblock = \"Linear Hydraulic Resistance\"\n\
             [connections]\n\"c.A\" = [\"f.A\", \"r.A\"]\n\"r.B\" = \"g.A\"\n"
        )
    };
    assert!(ModelFile::parse("ok.toml", &file("by LENGTH and diameter")).is_ok());
    let e = ModelFile::parse("bad.toml", &file("By lenght and diameter"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("bad.toml:3:8: block `c`: `spec`: `By lenght and diameter` is not an option (did you mean \"By length and diameter\"?)"),
        "{e}"
    );
}

#[test]
fn the_solver_options_are_read_from_the_simulation_table() {
    let file = |first: &str| {
        let rise = if first == "IDA" {
            "ida"
        } else {
            "Nearly constant"
        };
        format!(
            "[simulation]\nerror_test = \"all\"\nfirst_step = \"{first}\"\nmatrix_age = 0\n\
             max_order = 2\norder_rise = \"{rise}\"\n\
             [blocks.f]\nblock = \"Hydraulic Fluid\"\n[blocks.g]\nblock = \"Hydraulic Reference\"\n\
             [blocks.r]\nblock = \"Linear Hydraulic Resistance\"\n\
             [connections]\n\"r.A\" = \"f.A\"\n\"r.B\" = \"g.A\"\n"
        )
    };
    let defaults = SimOptions::default();
    assert_eq!(defaults.first_step, FirstStep::Searched);
    assert_eq!(defaults.order_rise, OrderRise::NearlyConstant);
    for (name, first, rise) in [
        ("IDA", FirstStep::Ida, OrderRise::Ida),
        ("searched", FirstStep::Searched, OrderRise::NearlyConstant),
    ] {
        let model = ModelFile::parse("ok.toml", &file(name)).unwrap();
        assert_eq!(model.options.first_step, first);
        assert_eq!(model.options.order_rise, rise);
        assert_eq!(model.options.error_test, ErrorTest::All);
        assert_eq!(model.options.matrix_age, None, "0: IDA's rule");
        assert_eq!(model.options.max_order, 2);
    }
    assert_eq!(defaults.matrix_age, Some(20));
    assert_eq!(defaults.max_order, 5);
    let e = ModelFile::parse("bad.toml", &file("seached"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains(
            "bad.toml:3:14: `first_step`: `seached` is not an option (did you mean \"searched\"?)"
        ),
        "{e}"
    );
}

#[test]
fn a_block_refusing_a_value_is_reported_at_that_value() {
    let text = "[blocks.o]\nblock = \"Fixed Orifice\"\narea = -1\n\
                [blocks.f]\nblock = \"Hydraulic Fluid\"\n[blocks.g]\nblock = \"Hydraulic Reference\"\n\
                [connections]\n\"o.A\" = \"f.A\"\n\"o.B\" = \"g.A\"\n";
    let e = ModelFile::parse("neg.toml", text).unwrap_err();
    assert_eq!(e.list.len(), 1, "{e}");
    assert_eq!((e.list[0].line, e.list[0].column), (3, 8), "{e}");
    assert!(e.list[0].message.contains("block `o`"), "{e}");
    // an unconnected port is put at its block
    let text = "[blocks.o]\nblock = \"Fixed Orifice\"\n[blocks.f]\nblock = \"Hydraulic Fluid\"\n\
                [connections]\n\"o.A\" = \"f.A\"\n";
    let e = ModelFile::parse("open.toml", text).unwrap_err();
    assert_eq!(e.list[0].line, 1, "{e}");
    assert!(e.to_string().contains("port `o.B` is not connected"), "{e}");
}

#[test]
fn syntax_errors_and_unreadable_files_are_diagnostics() {
    let e = ModelFile::parse("syntax.toml", "[blocks.a]\nblock = \"Fixed Orifice\n").unwrap_err();
    assert_eq!(e.list[0].line, 2, "{e}");
    let e = ModelFile::open(Path::new("no/such/file.toml")).unwrap_err();
    assert!(e.to_string().contains("cannot read the file"), "{e}");
    let e = ModelFile::parse("empty.toml", "").unwrap_err();
    assert!(e.to_string().contains("no blocks"), "{e}");
}

#[test]
fn every_parameter_of_every_block_is_settable_by_name() {
    use hydro::core::component::ParamDefault;
    use hydro::core::param::{Quantity, Rows, Value, Values};
    let mut count = 0;
    for entry in hydro::lib::catalog::catalog() {
        let Some(make) = entry.item else {
            assert_eq!(entry.name, "Connection Port");
            continue;
        };
        let mut item = make();
        assert_eq!(item.parameter_infos().len(), entry.info.parameters.len());
        for p in entry.info.parameters {
            let value = match p.default {
                ParamDefault::Scalar(v) => Value::Scalar(Quantity::from(v)),
                ParamDefault::Integer(v) => Value::Scalar(Quantity::from(v as f64)),
                ParamDefault::Vector(v) => Value::Vector(Values::from(v)),
                ParamDefault::Matrix(m) => {
                    Value::Matrix(Rows::from(m.iter().map(|r| r.to_vec()).collect::<Vec<_>>()))
                }
                ParamDefault::Option(o) => Value::Text(o.to_uppercase()),
            };
            item.set(p.name, &value)
                .unwrap_or_else(|e| panic!("{}: `{}`: {e}", entry.name, p.name));
            count += 1;
            // a value of the wrong kind is refused by a message
            let wrong = match p.default {
                ParamDefault::Option(_) => Value::Vector(Values::from(vec![1.0, 2.0])),
                _ => Value::Text("many".into()),
            };
            assert!(
                item.set(p.name, &wrong).is_err(),
                "{}: `{}`",
                entry.name,
                p.name
            );
        }
        let e = item
            .set("no_such_parameter", &Value::Text("1".into()))
            .unwrap_err();
        assert!(
            e.starts_with("no parameter `no_such_parameter`"),
            "{}: {e}",
            entry.name
        );
    }
    assert!(count > 400, "{count} parameters");
}

#[test]
fn results_list_every_name_and_quote_labels() {
    let opts = SimOptions {
        t1: 0.02,
        ..SimOptions::default()
    };
    let r = orifice_circuit("p, supply", 1e6, 1e-4, &opts);
    // the names include the ports' aliases, which get accepts
    let signals = r.signals();
    assert!(
        signals.contains(&"orifice.A.p") && signals.contains(&"orifice.q"),
        "{signals:?}"
    );
    for s in &signals {
        assert!(r.get(s).is_some(), "{s}");
    }
    // a source's signal has no unit of its own: its SI values show in any unit
    let bar = r.get_in("p, supply.Y", "bar").unwrap();
    assert!((bar[bar.len() - 1] - 10.0).abs() < 1e-12, "{bar:?}");
    // a misspelt name gets the nearest
    let e = r.series("orifice.A.pp").unwrap_err();
    assert_eq!(e, "no signal `orifice.A.pp`; did you mean `orifice.A.p`?");
    // a label with a comma is quoted, so every row has the header's fields
    let csv_text = r.to_csv(&["p, supply.Y", "orifice.q"]).unwrap();
    assert!(
        csv_text.starts_with("time [s],\"p, supply.Y [1]\",orifice.q [m^3/s]\n"),
        "{csv_text}"
    );
    let mut rd = csv::Reader::from_reader(csv_text.as_bytes());
    assert_eq!(rd.headers().unwrap().len(), 3);
    assert!(rd.records().all(|row| row.unwrap().len() == 3));
}
