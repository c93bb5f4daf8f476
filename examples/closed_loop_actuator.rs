//! Closed-Loop Electrohydraulic Actuator with Proportional Valve (manual
//! demo `sh_closed_loop_actuator`).
//!
//! A position servo: a 4-way proportional valve, its spool driven by the
//! Proportional and Servo-Valve Actuator, controls a double-acting cylinder
//! fed by a variable-displacement pressure-compensated pump. The demo model
//! is lost; the values chosen here: the pump with the library defaults
//! (5 cm³/rad, setting 10 MPa, regulation range 0.6 MPa) driven at
//! 188 rad/s by an ideal angular velocity source, its pressure line a
//! 0.5 l Constant Volume Chamber (starting at 0); a 4-Way Directional Valve
//! with the library defaults (50 mm² at 5 mm); the valve actuator with the
//! library defaults (377 1/s, 2 ms, 0.3 m); the cylinder with a 10 cm² cap
//! and a 5 cm² rod-side area, 0.1 m stroke, the rest library defaults; a
//! 20 kg load with 500 N·s/m of viscous friction; a proportional controller
//! spool = 0.1·(reference − rod position) with the rod position from an
//! Ideal Translational Motion Sensor; the reference stepping from 0 to
//! 50 mm at 0.1 s; Hydraulic Fluid with its default; stop time 2 s. Writes
//! `out/closed_loop_actuator.{csv,png}`.

use std::error::Error;
use std::path::Path;

use hydro::core::plot::{Panel, Series, plot};
use hydro::core::results::Results;
use hydro::prelude::*;

/// Reference position after the step [m].
pub const REFERENCE: f64 = 0.05;
/// Pump drive speed [rad/s].
pub const PUMP_SPEED: f64 = 188.0;

/// The demo circuit (see the module's documentation for its values).
pub fn circuit() -> Circuit {
    let mut c = Circuit::new();
    // pump unit
    let speed = c.add("pump_speed", Source::new(Signal::Constant(PUMP_SPEED)));
    let motor = c.add("motor", IdealAngularVelocitySource::default());
    let frame_rot = c.add("frame_rot", MechanicalRotationalReference);
    let pump = c.add(
        "pump",
        VariableDisplacementPressureCompensatedPump::default(),
    );
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", HydraulicFluid::default());
    c.connect_signal(speed.Y, motor.S);
    c.connect(motor.C, frame_rot.R);
    c.connect(motor.R, pump.S);
    c.connect(pump.T, tank.A);
    // valve and cylinder
    let valve = c.add("valve", FourWayDirectionalValve::default());
    let cylinder = c.add(
        "cylinder",
        DoubleActingHydraulicCylinder::default().area_b((5.0, "cm^2")),
    );
    c.connect(pump.P, valve.P);
    c.connect(valve.T, tank.A);
    c.connect(valve.A, cylinder.A);
    c.connect(valve.B, cylinder.B);
    c.connect(fluid.A, pump.P);
    // the pressure line's volume
    let line = c.add("line", ConstantVolumeChamber::default().volume((0.5, "l")));
    c.connect(line.A, pump.P);
    // load
    let frame = c.add("frame", MechanicalTranslationalReference);
    let load = c.add("load", Mass::default().mass(20.0));
    let friction = c.add("friction", TranslationalDamper::default().d(500.0));
    let position = c.add("position", IdealTranslationalMotionSensor::default());
    c.connect(cylinder.C, frame.R);
    c.connect(cylinder.R, load.M);
    c.connect(load.M, friction.R);
    c.connect(friction.C, frame.R);
    c.connect(position.R, load.M);
    c.connect(position.C, frame.R);
    // controller: spool command = 0.1·(reference − position)
    let reference = c.add(
        "reference",
        Source::new(Signal::Step {
            time: 0.1,
            before: 0.0,
            after: REFERENCE,
        }),
    );
    let error = c.add("error", PsSubtract::default());
    let gain = c.add("controller", PsGain::default().gain(0.1));
    let actuator = c.add("actuator", ProportionalAndServoValveActuator::default());
    c.connect_signal(reference.Y, error.I1);
    c.connect_signal(position.P, error.I2);
    c.connect_signal(error.O, gain.I);
    c.connect_signal(gain.O, actuator.I);
    c.connect_signal(actuator.O, valve.S);
    c
}

/// The demo's run options over `t1` seconds.
pub fn options(t1: f64) -> SimOptions {
    SimOptions {
        t1,
        output_step: Some(2e-3),
        ..SimOptions::default()
    }
}

/// Builds and runs the demo over `t1` seconds.
pub fn run(t1: f64) -> Result<Results, Box<dyn Error>> {
    Ok(simulate(circuit().build()?, &options(t1))?)
}

fn main() -> Result<(), Box<dyn Error>> {
    let r = run(2.0)?;
    std::fs::create_dir_all("out")?;
    std::fs::write(
        "out/closed_loop_actuator.csv",
        r.to_csv(&[
            "reference.Y",
            "position.P",
            "actuator.O",
            "pump.P.p",
            "cylinder.A.p",
            "cylinder.B.p",
            "pump.q",
        ])?,
    )?;
    let t = &r.time;
    let reference = r.get_in("reference.Y", "1")?;
    let x = r.get("position.P").ok_or("no position")?;
    let spool = r.get_in("actuator.O", "mm")?;
    let p_pump = r.get_in("pump.P.p", "MPa")?;
    let p_a = r.get_in("cylinder.A.p", "MPa")?;
    let p_b = r.get_in("cylinder.B.p", "MPa")?;
    let mm = |v: &[f64]| v.iter().map(|x| x * 1e3).collect::<Vec<f64>>();
    let (reference, x) = (mm(&reference), mm(&x));
    plot(
        Path::new("out/closed_loop_actuator.png"),
        &[
            Panel {
                title: "Rod position",
                x_label: "time [s]",
                y_label: "x [mm]",
                series: vec![
                    Series::new("reference", t, &reference),
                    Series::new("rod", t, &x),
                ],
            },
            Panel {
                title: "Valve spool",
                x_label: "time [s]",
                y_label: "x [mm]",
                series: vec![Series::new("spool", t, &spool)],
            },
            Panel {
                title: "Pressures",
                x_label: "time [s]",
                y_label: "p [MPa]",
                series: vec![
                    Series::new("pump", t, &p_pump),
                    Series::new("chamber A", t, &p_a),
                    Series::new("chamber B", t, &p_b),
                ],
            },
        ],
    )?;
    println!(
        "closed-loop actuator: final rod position {:.3} mm (reference {:.1} mm), {} steps, {} events",
        x[x.len() - 1],
        REFERENCE * 1e3,
        r.stats.steps,
        r.stats.roots
    );
    println!("wrote out/closed_loop_actuator.csv and out/closed_loop_actuator.png");
    Ok(())
}
