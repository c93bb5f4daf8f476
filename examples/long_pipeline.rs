//! A long line at scale: a Segmented Pipeline of N segments from rest,
//! between a 0 -> 2 MPa sine pressure source (10 Hz, starting at its
//! minimum) and a fixed orifice to tank, simulated for 0.1 s.
//!
//! This is the circuit of the switching-at-scale benchmark
//! (`benches/pipeline.rs`): the Resistive Tubes switch regime at Re = 2000
//! and 4000 as the pressure wave travels down the line, so the number of
//! zero crossings grows with N. Values this example chooses: the pipeline's
//! defaults (d = 1 cm, L = 5 m), an orifice of 0.1 cm² (Cd = 0.7), the
//! default fluid. Run as `cargo run --release --example long_pipeline -- N
//! [T1] [steady]` (N = 50 and T1 = 0.1 s by default); prints the solver
//! counters and writes `out/long_pipeline.{csv,png}`. With `steady` the
//! same line starts instead from the steady state of a 1 MPa source that
//! then swings 1 -> 3 MPa (a Solver Configuration's steady-state start):
//! the per-step cost of a line at rest, most of it unexcited, against one
//! whose every value is of its physical size.

use std::error::Error;
use std::io::Write;
use std::path::Path;

use hydro::core::plot::{Panel, Series, plot};
use hydro::core::results::Results;
use hydro::prelude::*;

/// How the line starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Start {
    /// At rest: 0 -> 2 MPa, every pressure and flow zero at t = 0.
    Rest,
    /// In the steady state of 1 MPa, then 1 -> 3 MPa.
    Steady,
}

/// The circuit with `n` segments, at rest.
pub fn circuit(n: i64) -> Circuit {
    circuit_from(n, Start::Rest)
}

/// The circuit with `n` segments, starting as `start` says.
pub fn circuit_from(n: i64, start: Start) -> Circuit {
    let mut c = Circuit::new();
    let config = (start == Start::Steady)
        .then(|| c.add("config", SolverConfiguration::default().steady_state(true)));
    let bias = if config.is_some() { 2e6 } else { 1e6 };
    let sine = c.add(
        "sine",
        Source::new(Signal::Sine {
            amplitude: 1e6,
            frequency: 10.0,
            phase: -std::f64::consts::FRAC_PI_2,
            bias,
        }),
    );
    let src = c.add("source", IdealHydraulicPressureSource::default());
    let pipe = c.add("pipe", SegmentedPipeline::default().segments(n));
    let orifice = c.add("orifice", FixedOrifice::default().area((0.1, "cm^2")));
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", CustomHydraulicFluid::default());
    c.connect_signal(sine.Y, src.S);
    c.connect(src.T, tank.A);
    c.connect(src.P, pipe.A);
    c.connect(pipe.B, orifice.A);
    c.connect(orifice.B, tank.A);
    c.connect(fluid.A, pipe.A);
    if let Some(config) = config {
        c.connect(config.A, pipe.A);
    }
    c
}

/// Simulates the line of `n` segments from rest over `t1` seconds, with
/// outputs every `output_step` (every step if `None`).
pub fn run(n: i64, t1: f64, output_step: Option<f64>) -> Result<Results, Box<dyn Error>> {
    run_from(n, Start::Rest, t1, output_step)
}

/// [`run`] with the start `start`.
pub fn run_from(
    n: i64,
    start: Start,
    t1: f64,
    output_step: Option<f64>,
) -> Result<Results, Box<dyn Error>> {
    Ok(simulate(
        circuit_from(n, start).build()?,
        &options(t1, output_step),
    )?)
}

/// The run options over `t1` seconds, outputs every `output_step`.
pub fn options(t1: f64, output_step: Option<f64>) -> SimOptions {
    SimOptions {
        t1,
        output_step,
        ..SimOptions::default()
    }
}

fn main() -> Result<(), Box<dyn Error>> {
    let n: i64 = match std::env::args().nth(1) {
        Some(a) => a.parse()?,
        None => 50,
    };
    let t1: f64 = match std::env::args().nth(2) {
        Some(a) => a.parse()?,
        None => 0.1,
    };
    let from = match std::env::args().nth(3).as_deref() {
        Some("steady") => Start::Steady,
        Some(other) => return Err(format!("unknown start `{other}` (steady)").into()),
        None => Start::Rest,
    };
    let start = std::time::Instant::now();
    let r = run_from(n, from, t1, None)?;
    let elapsed = start.elapsed();
    std::fs::create_dir_all("out")?;
    let signals = ["source.P.p", "pipe.B.p", "orifice.q"];
    std::fs::write("out/long_pipeline.csv", r.to_csv(&signals)?)?;
    let inlet = r.get_in("source.P.p", "MPa")?;
    let outlet = r.get_in("pipe.B.p", "MPa")?;
    let flow = r.get_in("orifice.q", "lpm")?;
    plot(
        Path::new("out/long_pipeline.png"),
        &[
            Panel {
                title: "Long line: pressures",
                x_label: "time [s]",
                y_label: "pressure [MPa]",
                series: vec![
                    Series::new("inlet", &r.time, &inlet),
                    Series::new("outlet", &r.time, &outlet),
                ],
            },
            Panel {
                title: "Long line: orifice flow",
                x_label: "time [s]",
                y_label: "flow [lpm]",
                series: vec![Series::new("orifice", &r.time, &flow)],
            },
        ],
    )?;
    let s = r.stats;
    // a closed pipe (`long_pipeline | head -1`) ends the run with an error, not a panic
    let mut out = std::io::stdout().lock();
    writeln!(
        out,
        "N = {n}: {} unknowns, {} steps, {} events, {} Jacobians, {} Newton iterations, \
         {} residual evaluations, {} error-test failures, {:.3} s ({:.3} ms a step)",
        r.names().len(),
        s.steps,
        s.roots,
        s.jacobian_evals,
        s.newton_iters,
        s.residual_evals,
        s.error_test_fails,
        elapsed.as_secs_f64(),
        1e3 * elapsed.as_secs_f64() / s.steps.max(1) as f64
    )?;
    writeln!(out, "wrote out/long_pipeline.csv and out/long_pipeline.png")?;
    Ok(())
}
