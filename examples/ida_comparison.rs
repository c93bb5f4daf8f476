//! Steps and accuracy side by side: SUNDIALS IDA's local error test
//! ([`ErrorTest::All`]) and the circuits' default
//! ([`ErrorTest::EquationScaled`]), on a few circuits and tolerances.
//!
//! For each circuit a reference run (IDA's test, rtol 1e-8) gives the
//! "exact" outputs; each run is then measured by its worst error over the
//! outputs of the listed signals, relative to each signal's range (a
//! strict measure: an event a little earlier or later counts fully). Run
//! with `cargo run --release --example ida_comparison`; the table in
//! README.md ("Speed") comes from it.

use std::error::Error;

use hydro::core::dae::ErrorTest;
use hydro::core::results::Results;
use hydro::prelude::*;

#[allow(dead_code)]
#[path = "closed_loop_actuator.rs"]
mod closed_loop_actuator;
#[allow(dead_code)]
#[path = "hydraulic_flapper_nozzle_amplifier.rs"]
mod flapper;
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
            name: "simple_mechanical_system (1 s, smooth)",
            circuit: simple_mechanical::circuit,
            options: simple_mechanical::options(1.0),
            signals: &["load_sensor.P", "shaft_sensor.W"],
        },
    ]
}

/// Worst error over `signals` relative to each signal's range in `reference`.
fn error(run: &Results, reference: &Results, signals: &[&str]) -> Result<f64, Box<dyn Error>> {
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
        let e = a
            .iter()
            .zip(&b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        worst = worst.max(e / range);
    }
    Ok(worst)
}

fn main() -> Result<(), Box<dyn Error>> {
    println!(
        "{:<42} {:>6}  {:>18}  {:>18}",
        "circuit", "rtol", "IDA: steps / error", "default"
    );
    for case in cases() {
        let reference = simulate(
            (case.circuit)().build()?,
            &SimOptions {
                rtol: 1e-8,
                atol: case.options.atol * 1e-8 / case.options.rtol,
                error_test: ErrorTest::All,
                ..case.options.clone()
            },
        )?;
        for rtol in [1e-3, 1e-4, 1e-5, 1e-6] {
            let mut row = format!("{:<42} {:>6.0e}", case.name, rtol);
            for test in [ErrorTest::All, ErrorTest::EquationScaled] {
                let opts = SimOptions {
                    rtol,
                    atol: case.options.atol * rtol / case.options.rtol,
                    error_test: test,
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
