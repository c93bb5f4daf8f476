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

/// Checks `net`'s assembled iteration matrix dF/dy + cj·dF/dy' against
/// central differences of its residual along y_j + ε, y'_j + cj·ε, at a
/// point off the start values (`name` in the failure); returns how many
/// non-zero entries it checked.
#[allow(dead_code)]
pub fn assert_matrix_matches_finite_differences(
    net: &mut hydro::core::network::Network,
    name: &str,
) -> usize {
    use hydro::core::dae::DaeSystem;
    let (t, cj) = (0.1, 350.0);
    let n = net.len();
    let y: Vec<f64> = net
        .start()
        .iter()
        .enumerate()
        .map(|(i, y)| y * (1.0 + 1e-3 * (i % 5) as f64) + 1e-4 * (i % 3) as f64)
        .collect();
    let yp: Vec<f64> = (0..n).map(|i| 1e-2 * ((i % 7) as f64 - 3.0)).collect();
    let pattern = net.pattern();
    let mut values = vec![0.0; pattern.len()];
    net.begin_correction();
    net.jacobian(t, &y, &yp, cj, &mut values);
    let mut exact = vec![vec![0.0; n]; n];
    for (&(r, c), v) in pattern.iter().zip(&values) {
        exact[r][c] += v;
    }
    let row_scale: Vec<f64> = exact
        .iter()
        .map(|row| row.iter().fold(0.0f64, |m, v| m.max(v.abs())))
        .collect();
    let (mut rp, mut rm) = (vec![0.0; n], vec![0.0; n]);
    let mut nonzero = 0;
    for j in 0..n {
        let eps = 1e-6 * (1.0 + y[j].abs());
        let shifted = |s: f64| {
            let (mut ys, mut yps) = (y.clone(), yp.clone());
            ys[j] += s * eps;
            yps[j] += s * cj * eps;
            (ys, yps)
        };
        let ((yplus, ypplus), (yminus, ypminus)) = (shifted(1.0), shifted(-1.0));
        net.begin_correction();
        net.residual(t, &yplus, &ypplus, &mut rp).unwrap();
        net.residual(t, &yminus, &ypminus, &mut rm).unwrap();
        for i in 0..n {
            let fd = (rp[i] - rm[i]) / (2.0 * eps);
            // the difference's rounding: the residual's size over 2ε
            let rounding = 8.0 * f64::EPSILON * rp[i].abs().max(rm[i].abs()) / eps;
            let tol = 1e-5 * exact[i][j].abs().max(1e-3 * row_scale[i]) + rounding + 1e-9;
            assert!(
                (fd - exact[i][j]).abs() <= tol,
                "{name}: d{}/d{} = {}, finite difference {fd}",
                net.equation_name(i),
                net.names()[j],
                exact[i][j]
            );
            nonzero += usize::from(exact[i][j] != 0.0);
        }
    }
    nonzero
}
