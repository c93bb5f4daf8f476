//! Mechanical Rotational System with Stick-Slip Motion (manual demo
//! `sh_rot_system_stick_slip`).
//!
//! An ideal angular velocity source drives a load inertia through a
//! Rotational Friction element whose breakaway torque exceeds its Coulomb
//! torque; the load is held to the frame by a spring and a damper. While
//! stuck, the load follows the source and winds the spring up; when the
//! spring torque reaches the breakaway torque the load breaks loose, the
//! friction drops toward the Coulomb level and the load slips back until it
//! is caught again: a sawtooth at constant source speed. The demo model is
//! lost; the values chosen here: the source speed rising to 1 rad/s in
//! 0.1 s, held until 4 s, back to 0 by 4.1 s; the friction with the
//! library defaults (breakaway 25 N·m, Coulomb 20 N·m, viscous
//! 0.001 N·m·s/rad, transition 10 s/rad, threshold 1e-4 rad/s); the load
//! 0.01 kg·m² on a 100 N·m/rad spring and a 0.1 N·m·s/rad damper; stop time
//! 5 s. Writes `out/rot_system_stick_slip.{csv,png}`.

use std::error::Error;
use std::path::Path;

use hydro::core::plot::{Panel, Series, plot};
use hydro::core::results::Results;
use hydro::core::table::{Curve, Extrapolation, Method};
use hydro::prelude::*;

/// Spring rate of the load's restraint [N·m/rad].
pub const SPRING: f64 = 100.0;

/// Builds and runs the demo over `t1` seconds.
pub fn run(t1: f64) -> Result<Results, Box<dyn Error>> {
    let mut c = Circuit::new();
    let profile = Curve::new(
        &[0.0, 0.1, 4.0, 4.1],
        &[0.0, 1.0, 1.0, 0.0],
        Method::Linear,
        Extrapolation::FromLastPoint,
    )?;
    let command = c.add("speed_command", Source::new(Signal::Table(profile)));
    let drive = c.add("drive", IdealAngularVelocitySource::default());
    let frame = c.add("frame", MechanicalRotationalReference);
    let friction = c.add("friction", RotationalFriction::default());
    let load = c.add("load", Inertia::default().inertia(0.01));
    let spring = c.add("spring", RotationalSpring::default().k(SPRING));
    let damper = c.add("damper", RotationalDamper::default().d(0.1));
    let drive_sensor = c.add("drive_sensor", IdealRotationalMotionSensor::default());
    let load_sensor = c.add("load_sensor", IdealRotationalMotionSensor::default());
    c.connect_signal(command.Y, drive.S);
    c.connect(drive.C, frame.R);
    c.connect(drive.R, friction.R);
    c.connect(friction.C, load.I);
    c.connect(load.I, spring.R);
    c.connect(spring.C, frame.R);
    c.connect(load.I, damper.R);
    c.connect(damper.C, frame.R);
    c.connect(drive_sensor.R, drive.R);
    c.connect(drive_sensor.C, frame.R);
    c.connect(load_sensor.R, load.I);
    c.connect(load_sensor.C, frame.R);
    let opts = SimOptions {
        t1,
        output_step: Some(2e-3),
        rtol: 1e-6,
        atol: 1e-8,
        ..SimOptions::default()
    };
    Ok(simulate(c.build()?, &opts)?)
}

fn main() -> Result<(), Box<dyn Error>> {
    let r = run(5.0)?;
    std::fs::create_dir_all("out")?;
    std::fs::write(
        "out/rot_system_stick_slip.csv",
        r.to_csv(&[
            "drive_sensor.W",
            "load_sensor.W",
            "load_sensor.A",
            "friction.t",
            "spring.t",
        ])?,
    )?;
    let t = &r.time;
    let w_drive = r.get("drive_sensor.W").ok_or("no drive speed")?;
    let w_load = r.get("load_sensor.W").ok_or("no load speed")?;
    let t_friction = r.get("friction.t").ok_or("no friction torque")?;
    let t_spring = r.get("spring.t").ok_or("no spring torque")?;
    plot(
        Path::new("out/rot_system_stick_slip.png"),
        &[
            Panel {
                title: "Angular velocities",
                x_label: "time [s]",
                y_label: "w [rad/s]",
                series: vec![
                    Series::new("source", t, &w_drive),
                    Series::new("load", t, &w_load),
                ],
            },
            Panel {
                title: "Torques",
                x_label: "time [s]",
                y_label: "T [N*m]",
                series: vec![
                    Series::new("friction", t, &t_friction),
                    Series::new("spring", t, &t_spring),
                ],
            },
        ],
    )?;
    let max = |v: &[f64]| v.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    println!(
        "stick-slip: peak spring torque {:.2} N*m, peak load speed {:.2} rad/s, {} steps, {} events",
        max(&t_spring),
        max(&w_load),
        r.stats.steps,
        r.stats.roots
    );
    println!("wrote out/rot_system_stick_slip.csv and out/rot_system_stick_slip.png");
    Ok(())
}
