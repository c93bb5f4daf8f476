//! Simple Mechanical System (manual demo `sh_simple_mechanical_system`).
//!
//! A Wheel and Axle converts a motor's rotation into the translation of a
//! load on a spring. The demo model is lost; the values chosen here: an
//! Ideal Torque Source stepping to 10 N·m at 0.1 s on a 0.01 kg·m² inertia;
//! a Wheel and Axle of 50 mm radius (drives in the positive direction); a
//! 5 kg mass on a 1e4 N/m spring and a 100 N·s/m damper to the frame; stop
//! time 1 s. Reflected to the rod, the system is one mass
//! m + J/r² = 9 kg: the load settles at T/(r·k) = 20 mm after a damped
//! oscillation of ζ = 1/6. Writes `out/simple_mechanical_system.{csv,png}`.

use std::error::Error;
use std::path::Path;

use hydro::core::plot::{Panel, Series, plot};
use hydro::core::results::Results;
use hydro::prelude::*;

/// Motor torque after the step [N·m].
pub const TORQUE: f64 = 10.0;
/// Wheel radius [m].
pub const RADIUS: f64 = 0.05;
/// Inertia of the motor and wheel [kg·m²].
pub const INERTIA: f64 = 0.01;
/// Load mass [kg].
pub const MASS: f64 = 5.0;
/// Spring rate [N/m].
pub const SPRING: f64 = 1e4;
/// Damping [N·s/m].
pub const DAMPING: f64 = 100.0;

/// The demo circuit (see the module's documentation for its values).
pub fn circuit() -> Circuit {
    let mut c = Circuit::new();
    let torque = c.add(
        "torque",
        Source::new(Signal::Step {
            time: 0.1,
            before: 0.0,
            after: TORQUE,
        }),
    );
    let motor = c.add("motor", IdealTorqueSource::default());
    let frame_rot = c.add("frame_rot", MechanicalRotationalReference);
    let rotor = c.add("rotor", Inertia::default().inertia(INERTIA));
    let wheel = c.add("wheel", WheelAndAxle::default().radius(RADIUS));
    let load = c.add("load", Mass::default().mass(MASS));
    let spring = c.add("spring", TranslationalSpring::default().k(SPRING));
    let damper = c.add("damper", TranslationalDamper::default().d(DAMPING));
    let frame = c.add("frame", MechanicalTranslationalReference);
    let shaft = c.add("shaft_sensor", IdealRotationalMotionSensor::default());
    let position = c.add("load_sensor", IdealTranslationalMotionSensor::default());
    c.connect_signal(torque.Y, motor.S);
    c.connect(motor.C, frame_rot.R);
    c.connect(motor.R, rotor.I);
    c.connect(rotor.I, wheel.A);
    c.connect(wheel.P, load.M);
    c.connect(load.M, spring.R);
    c.connect(spring.C, frame.R);
    c.connect(load.M, damper.R);
    c.connect(damper.C, frame.R);
    c.connect(shaft.R, rotor.I);
    c.connect(shaft.C, frame_rot.R);
    c.connect(position.R, load.M);
    c.connect(position.C, frame.R);
    c
}

/// The demo's run options over `t1` seconds.
pub fn options(t1: f64) -> SimOptions {
    SimOptions {
        t1,
        output_step: Some(1e-3),
        rtol: 1e-7,
        atol: 1e-10,
        ..SimOptions::default()
    }
}

/// Builds and runs the demo over `t1` seconds.
pub fn run(t1: f64) -> Result<Results, Box<dyn Error>> {
    Ok(simulate(circuit().build()?, &options(t1))?)
}

fn main() -> Result<(), Box<dyn Error>> {
    let r = run(1.0)?;
    std::fs::create_dir_all("out")?;
    std::fs::write(
        "out/simple_mechanical_system.csv",
        r.to_csv(&[
            "torque.Y",
            "shaft_sensor.W",
            "load_sensor.P",
            "load_sensor.V",
        ])?,
    )?;
    let t = &r.time;
    let x = r.get_in("load_sensor.P", "mm")?;
    let w = r.get("shaft_sensor.W").ok_or("no shaft speed")?;
    plot(
        Path::new("out/simple_mechanical_system.png"),
        &[
            Panel {
                title: "Load position",
                x_label: "time [s]",
                y_label: "x [mm]",
                series: vec![Series::new("load", t, &x)],
            },
            Panel {
                title: "Shaft speed",
                x_label: "time [s]",
                y_label: "w [rad/s]",
                series: vec![Series::new("shaft", t, &w)],
            },
        ],
    )?;
    println!(
        "simple mechanical system: load at {:.3} mm, {} steps",
        x[x.len() - 1],
        r.stats.steps
    );
    println!("wrote out/simple_mechanical_system.csv and out/simple_mechanical_system.png");
    Ok(())
}
