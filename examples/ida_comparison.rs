//! Steps and accuracy side by side: SUNDIALS IDA's controller (its local
//! error test [`ErrorTest::All`], its first step [`FirstStep::Ida`] and no
//! age limit on the iteration matrix), the circuits' error test with IDA's
//! first step, and the circuits' default ([`ErrorTest::EquationScaled`],
//! [`FirstStep::Searched`]), both with the circuits' matrix age limit
//! ([`MATRIX_STEPS`]), on a few circuits and tolerances.
//!
//! For each circuit a reference run (IDA's test, rtol 1e-8) gives the
//! "exact" outputs (IDA's controller at rtol 1e-8); each run is then measured by its worst error over the
//! outputs of the listed signals, relative to each signal's range (a
//! strict measure: an event a little earlier or later counts fully). Run
//! with `cargo run --release --example ida_comparison`; the table in
//! README.md ("Speed") comes from it.

use std::collections::HashMap;
use std::error::Error;

use hydro::core::dae::{ErrorTest, FirstStep, MATRIX_STEPS, OrderRise};
use hydro::core::results::Results;
use hydro::prelude::*;

#[allow(dead_code)]
#[path = "closed_loop_actuator.rs"]
mod closed_loop_actuator;
#[allow(dead_code)]
#[path = "hydraulic_flapper_nozzle_amplifier.rs"]
mod flapper;
#[allow(dead_code)]
#[path = "translational_hardstop.rs"]
mod hardstop;
#[allow(dead_code)]
#[path = "long_pipeline.rs"]
mod long_pipeline;
#[allow(dead_code)]
#[path = "simple_mechanical_system.rs"]
mod simple_mechanical;
#[allow(dead_code)]
#[path = "circuit_single_acting_cylinder.rs"]
mod single_acting;

/// One circuit of the comparison.
struct Case {
    name: &'static str,
    circuit: fn() -> Circuit,
    options: SimOptions,
    signals: &'static [&'static str],
}

fn cases() -> Vec<Case> {
    vec![
        Case {
            name: "long_pipeline N=20 (0.05 s)",
            circuit: || long_pipeline::circuit(20),
            options: SimOptions {
                t1: 0.05,
                output_step: Some(1e-4),
                ..SimOptions::default()
            },
            signals: &["pipe.B.p", "orifice.q"],
        },
        Case {
            name: "closed_loop_actuator (2 s)",
            circuit: closed_loop_actuator::circuit,
            options: closed_loop_actuator::options(2.0),
            signals: &["position.P", "cylinder.A.p"],
        },
        Case {
            name: "circuit_single_acting_cylinder (5 s)",
            circuit: single_acting::circuit,
            options: single_acting::options(5.0),
            signals: &["cylinder.P", "cylinder.A.p"],
        },
        Case {
            name: "hydraulic_flapper_nozzle_amplifier (2 s)",
            circuit: flapper::circuit,
            options: flapper::options(2.0),
            signals: &["spool_sensor.P", "chamber1.p"],
        },
        Case {
            name: "translational_hardstop (1.2 s)",
            circuit: hardstop::circuit,
            options: hardstop::options(1.2),
            signals: &["sensor2.P", "stop.f"],
        },
        Case {
            name: "simple_mechanical_system (1 s, smooth)",
            circuit: simple_mechanical::circuit,
            options: simple_mechanical::options(1.0),
            signals: &["load_sensor.P", "shaft_sensor.W"],
        },
    ]
}

/// Worst error over `signals` relative to each signal's range in
/// `reference`, over the output times both runs recorded once (a row that
/// an event added, or the two rows of a time an event split, are left out:
/// rows are paired by time, not by position).
fn error(run: &Results, reference: &Results, signals: &[&str]) -> Result<f64, Box<dyn Error>> {
    let once = |r: &Results| {
        let mut rows: HashMap<u64, Option<usize>> = HashMap::new();
        for (i, t) in r.time.iter().enumerate() {
            rows.entry(t.to_bits())
                .and_modify(|row| *row = None)
                .or_insert(Some(i));
        }
        rows
    };
    let (ours, theirs) = (once(run), once(reference));
    let pairs: Vec<(usize, usize)> = ours
        .iter()
        .filter_map(|(t, i)| Some(((*i)?, theirs.get(t).copied().flatten()?)))
        .collect();
    if pairs.is_empty() {
        return Err("the runs share no output time".into());
    }
    let mut worst: f64 = 0.0;
    for s in signals {
        let (a, b) = (
            run.get(s).ok_or(format!("no signal {s}"))?,
            reference.get(s).ok_or(format!("no signal {s}"))?,
        );
        let (lo, hi) = b
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
                (l.min(*v), h.max(*v))
            });
        let range = (hi - lo).max(f64::MIN_POSITIVE);
        let e = pairs
            .iter()
            .map(|&(i, j)| (a[i] - b[j]).abs())
            .fold(0.0, f64::max);
        worst = worst.max(e / range);
    }
    Ok(worst)
}

/// The three controllers compared: error test, first step, order rise and
/// matrix age limit (IDA's: none).
const CONTROLLERS: [(ErrorTest, FirstStep, OrderRise, Option<usize>); 3] = [
    (ErrorTest::All, FirstStep::Ida, OrderRise::Ida, None),
    (
        ErrorTest::EquationScaled,
        FirstStep::Ida,
        OrderRise::Ida,
        Some(MATRIX_STEPS),
    ),
    (
        ErrorTest::EquationScaled,
        FirstStep::Searched,
        OrderRise::NearlyConstant,
        Some(MATRIX_STEPS),
    ),
];

fn main() -> Result<(), Box<dyn Error>> {
    println!(
        "{:<42} {:>6}  {:>18}  {:>18}  {:>18}",
        "circuit", "rtol", "IDA: steps / error", "scaled test", "default"
    );
    for case in cases() {
        let reference = simulate(
            (case.circuit)().build()?,
            &SimOptions {
                rtol: 1e-8,
                atol: case.options.atol * 1e-8 / case.options.rtol,
                error_test: ErrorTest::All,
                first_step: FirstStep::Ida,
                order_rise: OrderRise::Ida,
                matrix_age: None,
                ..case.options.clone()
            },
        )?;
        for rtol in [1e-3, 1e-4, 1e-5, 1e-6] {
            let mut row = format!("{:<42} {:>6.0e}", case.name, rtol);
            for (error_test, first_step, order_rise, matrix_age) in CONTROLLERS {
                let opts = SimOptions {
                    rtol,
                    atol: case.options.atol * rtol / case.options.rtol,
                    error_test,
                    first_step,
                    order_rise,
                    matrix_age,
                    ..case.options.clone()
                };
                let cell = match simulate((case.circuit)().build()?, &opts) {
                    Ok(r) => format!(
                        "{:>7} / {:>8.1e}",
                        r.stats.steps,
                        error(&r, &reference, case.signals)?
                    ),
                    Err(e) => format!("{:>18}", format!("failed at {:.3}", e.t)),
                };
                row += &format!("  {cell}");
            }
            println!("{row}");
        }
    }
    Ok(())
}
