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
