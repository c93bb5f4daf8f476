//! Graetz Flow Control Circuit (manual demo `sh_Graetz_circuit`).
//!
//! Four check valves arranged as a bridge rectifier route the line flow
//! through a flow control valve in one direction, whatever the direction of
//! the flow in the main line. The demo model is lost; the values chosen
//! here: the line driven by an ideal pressure source alternating as
//! 5 MPa·sin(2π·0.5 Hz·t) against the tank; four Check Valves with the
//! library defaults (cracking at 0.03 MPa, fully open at 0.12 MPa); a
//! Pressure-Compensated Flow Control Valve with the library defaults, its
//! control member held at 0.25 mm (half its 0.5 mm maximum opening, so
//! 25 mm² of area); Hydraulic Fluid with its default; stop time 4 s. Bridge:
//! line → cv_in_line → X, tank → cv_in_tank → X, X → valve → Y,
//! Y → cv_out_tank → tank, Y → cv_out_line → line. Writes
//! `out/graetz_circuit.{csv,png}`.

use std::error::Error;
use std::f64::consts::PI;
use std::path::Path;

use hydro::core::plot::{Panel, Series, plot};
use hydro::core::results::Results;
use hydro::prelude::*;

/// Amplitude of the line pressure [Pa].
pub const LINE_AMPLITUDE: f64 = 5e6;
/// Control member position of the flow control valve [m].
pub const OPENING: f64 = 2.5e-4;

/// Builds and runs the demo over `t1` seconds.
pub fn run(t1: f64) -> Result<Results, Box<dyn Error>> {
    let mut c = Circuit::new();
    let line_signal = c.add(
        "line_pressure",
        Source::new(Signal::Sine {
            amplitude: LINE_AMPLITUDE,
            frequency: 0.5,
            phase: 0.0,
            bias: 0.0,
        }),
    );
    let line = c.add("line", IdealHydraulicPressureSource::default());
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", HydraulicFluid::default());
    let cv_in_line = c.add("cv_in_line", CheckValve::default());
    let cv_in_tank = c.add("cv_in_tank", CheckValve::default());
    let cv_out_line = c.add("cv_out_line", CheckValve::default());
    let cv_out_tank = c.add("cv_out_tank", CheckValve::default());
    let valve = c.add("valve", PressureCompensatedFlowControlValve::default());
    let opening = c.add("opening", Source::new(Signal::Constant(OPENING)));
    c.connect_signal(line_signal.Y, line.S);
    c.connect(line.T, tank.A);
    // inlet side of the bridge: whichever of line and tank is higher feeds X
    c.connect(line.P, cv_in_line.A);
    c.connect(tank.A, cv_in_tank.A);
    c.connect(cv_in_line.B, valve.A);
    c.connect(cv_in_tank.B, valve.A);
    // outlet side: Y returns to whichever is lower
    c.connect(valve.B, cv_out_line.A);
    c.connect(valve.B, cv_out_tank.A);
    c.connect(cv_out_line.B, line.P);
    c.connect(cv_out_tank.B, tank.A);
    c.connect_signal(opening.Y, valve.C);
    c.connect(fluid.A, valve.A);
    let opts = SimOptions {
        t1,
        output_step: Some(5e-3),
        ..SimOptions::default()
    };
    Ok(simulate(c.build()?, &opts)?)
}

/// The line pressure at `t` [Pa].
pub fn line_pressure(t: f64) -> f64 {
    LINE_AMPLITUDE * (2.0 * PI * 0.5 * t).sin()
}

fn main() -> Result<(), Box<dyn Error>> {
    let r = run(4.0)?;
    std::fs::create_dir_all("out")?;
    std::fs::write(
        "out/graetz_circuit.csv",
        r.to_csv(&[
            "line.P.p",
            "line.q",
            "valve.orifice.q",
            "valve.A.p",
            "valve.B.p",
        ])?,
    )?;
    let t = &r.time;
    let p = r.get_in("line.P.p", "MPa")?;
    let q_line = r.get_in("line.q", "lpm")?;
    let q_valve = r.get_in("valve.orifice.q", "lpm")?;
    plot(
        Path::new("out/graetz_circuit.png"),
        &[
            Panel {
                title: "Line pressure",
                x_label: "time [s]",
                y_label: "p [MPa]",
                series: vec![Series::new("line", t, &p)],
            },
            Panel {
                title: "Flow rates",
                x_label: "time [s]",
                y_label: "q [lpm]",
                series: vec![
                    Series::new("line (source)", t, &q_line),
                    Series::new("flow control valve", t, &q_valve),
                ],
            },
        ],
    )?;
    let max = |v: &[f64]| v.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let min = |v: &[f64]| v.iter().cloned().fold(f64::INFINITY, f64::min);
    println!(
        "Graetz circuit: line flow {:.2}..{:.2} lpm, valve flow {:.2}..{:.2} lpm, {} steps, {} events",
        min(&q_line),
        max(&q_line),
        min(&q_valve),
        max(&q_valve),
        r.stats.steps,
        r.stats.roots
    );
    println!("wrote out/graetz_circuit.csv and out/graetz_circuit.png");
    Ok(())
}
