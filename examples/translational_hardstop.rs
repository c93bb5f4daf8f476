//! Mechanical System with Translational Hard Stop (manual demo
//! `sh_mechanical_system_translational_hardstop`).
//!
//! Two masses interact through a hard stop; the left one is driven by an
//! ideal velocity source. The demo model is lost; the values chosen here:
//! v₁(t) = 0.1·sin(2π·0.5·t) m/s (amplitude of x₁: 0.1/π ≈ 31.8 mm), masses
//! 1 kg and 2 kg, the stop with the manual's defaults (bounds ±5 mm,
//! 10e6 N/m, 150 N·s/m), and a 50 N·s/m damper from the second mass to the
//! frame, which holds it where it was pushed. Plotting x₂ against x₁ gives
//! the hysteresis loop the manual describes: x₂ follows x₁ only once the
//! 5 mm gap is closed, so the loop is about 2 × 5 mm wide. Writes
//! `out/translational_hardstop.{csv,png}`.

use std::error::Error;
use std::path::Path;

use hydro::core::plot::{Panel, Series, plot};
use hydro::core::results::Results;
use hydro::prelude::*;

/// The demo's circuit.
pub fn circuit() -> Circuit {
    let mut c = Circuit::new();
    let drive = c.add(
        "drive",
        Source::new(Signal::Sine {
            amplitude: 0.1,
            frequency: 0.5,
            phase: 0.0,
            bias: 0.0,
        }),
    );
    let vs = c.add(
        "velocity_source",
        IdealTranslationalVelocitySource::default(),
    );
    let m1 = c.add("mass1", Mass::default().mass(1.0));
    let m2 = c.add("mass2", Mass::default().mass(2.0));
    let stop = c.add("stop", TranslationalHardStop::default());
    let damper = c.add("damper", TranslationalDamper::default().d(50.0));
    let s1 = c.add("sensor1", IdealTranslationalMotionSensor::default());
    let s2 = c.add("sensor2", IdealTranslationalMotionSensor::default());
    let frame = c.add("frame", MechanicalTranslationalReference);
    c.connect_signal(drive.Y, vs.S);
    c.connect(vs.C, frame.R);
    c.connect(vs.R, m1.M);
    c.connect(m1.M, stop.R);
    c.connect(stop.C, m2.M);
    c.connect(m2.M, damper.R);
    c.connect(damper.C, frame.R);
    c.connect(s1.R, m1.M);
    c.connect(s1.C, frame.R);
    c.connect(s2.R, m2.M);
    c.connect(s2.C, frame.R);
    c
}

/// The demo's run options over `t1` seconds.
pub fn options(t1: f64) -> SimOptions {
    SimOptions {
        t1,
        output_step: Some(2e-3),
        rtol: 1e-6,
        atol: 1e-8,
        ..SimOptions::default()
    }
}

/// Builds and runs the demo over `t1` seconds.
pub fn run(t1: f64) -> Result<Results, Box<dyn Error>> {
    Ok(simulate(circuit().build()?, &options(t1))?)
}

fn main() -> Result<(), Box<dyn Error>> {
    let r = run(6.0)?;
    let (x1, x2) = (r.get_in("sensor1.P", "mm")?, r.get_in("sensor2.P", "mm")?);
    std::fs::create_dir_all("out")?;
    std::fs::write(
        "out/translational_hardstop.csv",
        r.to_csv(&["sensor1.P", "sensor2.P", "sensor1.V", "sensor2.V", "stop.f"])?,
    )?;
    plot(
        Path::new("out/translational_hardstop.png"),
        &[
            Panel {
                title: "Displacements",
                x_label: "time [s]",
                y_label: "x [mm]",
                series: vec![
                    Series::new("x1 (driven mass)", &r.time, &x1),
                    Series::new("x2 (second mass)", &r.time, &x2),
                ],
            },
            Panel {
                title: "Hysteresis: x2 against x1",
                x_label: "x1 [mm]",
                y_label: "x2 [mm]",
                series: vec![Series::new("x2(x1)", &x1, &x2)],
            },
        ],
    )?;
    let max = |v: &[f64]| v.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    println!(
        "translational hard stop: x1 max {:.2} mm, x2 max {:.2} mm, {} steps, {} events",
        max(&x1),
        max(&x2),
        r.stats.steps,
        r.stats.roots
    );
    println!("wrote out/translational_hardstop.csv and out/translational_hardstop.png");
    Ok(())
}
