//! Helpers shared by the demo tests.

use hydro::core::results::Results;
use hydro::prelude::*;

/// Builds `c` and simulates it from 0 to `t1` with the default options.
#[allow(dead_code)] // each test crate uses some of the helpers
pub fn run(c: Circuit, t1: f64) -> Results {
    let opts = SimOptions {
        t1,
        ..SimOptions::default()
    };
    simulate(c.build().unwrap(), &opts).unwrap()
}

/// The circuit file `text` run with `settings` applied (`hydro run
/// --set`'s); a run that stops fails the test, naming `case`.
#[allow(dead_code)]
pub fn run_model(text: &str, settings: &[impl AsRef<str>], case: &str) -> Results {
    let mut model = hydro::model::ModelFile::parse("model.toml", text).unwrap();
    for setting in settings {
        hydro::model::apply_setting(&mut model, setting.as_ref()).unwrap();
    }
    simulate(model.network().unwrap(), &model.options).unwrap_or_else(|e| panic!("{case}: {e}"))
}

/// The value of `name` at the output time `t` (which must be one).
#[allow(dead_code)]
pub fn at(r: &Results, name: &str, t: f64) -> f64 {
    let k = r
        .time
        .iter()
        .position(|ti| (ti - t).abs() < 1e-9)
        .unwrap_or_else(|| panic!("no output at {t}"));
    r.get(name).unwrap_or_else(|| panic!("no signal {name}"))[k]
}

/// The valve actuators' motion profile by hand (errata's proposal): the
/// fraction of the travel covered at u = τ/T, a third of dwell, a third of
/// constant acceleration, a third at constant speed.
#[allow(dead_code)] // used by the actuator demos' tests only
pub fn actuator_profile(u: f64) -> f64 {
    if u < 1.0 / 3.0 {
        0.0
    } else if u < 2.0 / 3.0 {
        (3.0 * u - 1.0).powi(2) / 3.0
    } else if u < 1.0 {
        1.0 / 3.0 + 2.0 / 3.0 * (3.0 * u - 2.0)
    } else {
        1.0
    }
}

/// A chamber of `vol` charged through a laminar resistance `r` from an
/// ideal pressure source following `level`, in `fluid`: the RC circuit of
/// several tests (τ = r·vol/E for a gas-free liquid). Returns the circuit
/// and the chamber's port, for more blocks to join it.
#[allow(dead_code)]
pub fn rc_charge(
    level: Signal,
    r: f64,
    vol: f64,
    fluid: CustomHydraulicFluid,
) -> (
    Circuit,
    hydro::core::component::Port<hydro::lib::foundation::domains::Hydraulic>,
) {
    let mut c = Circuit::new();
    let level = c.add("level", Source::new(level));
    let source = c.add("source", IdealHydraulicPressureSource::default());
    let resistance = c.add("r", LinearHydraulicResistance::default().resistance(r));
    let chamber = c.add("chamber", ConstantVolumeChamber::default().volume(vol));
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", fluid);
    c.connect_signal(level.Y, source.S);
    c.connect(source.T, tank.A);
    c.connect(source.P, resistance.A);
    c.connect(resistance.B, chamber.A);
    c.connect(fluid.A, chamber.A);
    (c, chamber.A)
}
