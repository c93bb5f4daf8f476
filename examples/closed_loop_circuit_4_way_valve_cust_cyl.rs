//! Closed-Loop Circuit with 4-Way Valve and Custom Cylinder (manual demo
//! `sh_closed_loop_circuit_4_way_valve_cust_cyl`).
//!
//! A closed-loop position circuit: an open-centre, symmetrical 4-way valve
//! drives a cylinder assembled from elementary blocks (two Translational
//! Hydro-Mechanical Converters, two Variable Volume Chambers, a Translational
//! Hard Stop and a motion sensor). The demo model is lost; the values
//! chosen here: a 10 MPa ideal supply; a 4-Way Directional Valve with the
//! library defaults (50 mm² at 5 mm) and all four paths open by 0.1 mm at
//! neutral (open centre, symmetrical); the custom cylinder 10 cm² on both
//! sides, ±50 mm about mid-stroke (stop defaults otherwise), 10 cm³ dead
//! volume plus half the stroke's volume per chamber; a 10 kg load with
//! 500 N·s/m of friction; a proportional controller spool =
//! 0.05·(reference − position); the reference +20 mm from 0.1 s and −20 mm
//! from 1 s; Hydraulic Fluid with its default; stop time 2 s. Writes
//! `out/closed_loop_circuit_4_way_valve_cust_cyl.{csv,png}`.

use std::error::Error;
use std::path::Path;

use hydro::core::plot::{Panel, Series, plot};
use hydro::core::results::Results;
use hydro::core::table::{Curve, Extrapolation, Method};
use hydro::prelude::*;

/// Supply pressure [Pa].
pub const SUPPLY: f64 = 10e6;
/// Opening of each valve path at neutral [m].
pub const CENTRE_OPENING: f64 = 1e-4;
/// Piston area, both sides [m^2].
pub const AREA: f64 = 1e-3;

/// Builds and runs the demo over `t1` seconds.
pub fn run(t1: f64) -> Result<Results, Box<dyn Error>> {
    let mut c = Circuit::new();
    let supply_p = c.add("supply_pressure", Source::new(Signal::Constant(SUPPLY)));
    let supply = c.add("supply", IdealHydraulicPressureSource::default());
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", HydraulicFluid::default());
    c.connect_signal(supply_p.Y, supply.S);
    c.connect(supply.T, tank.A);
    let valve = c.add(
        "valve",
        FourWayDirectionalValve::default()
            .x0_pa(CENTRE_OPENING)
            .x0_pb(CENTRE_OPENING)
            .x0_at(CENTRE_OPENING)
            .x0_bt(CENTRE_OPENING),
    );
    c.connect(supply.P, valve.P);
    c.connect(valve.T, tank.A);
    c.connect(fluid.A, valve.P);
    // the custom cylinder
    let frame = c.add("frame", MechanicalTranslationalReference);
    let rod = c.add("rod", Mass::default().mass(10.0));
    let friction = c.add("friction", TranslationalDamper::default().d(500.0));
    let sensor = c.add("position", IdealTranslationalMotionSensor::default());
    let stop = c.add(
        "stop",
        TranslationalHardStop::default().upper(0.05).lower(-0.05),
    );
    let v0 = 1e-5 + AREA * 0.05;
    for (side, port, push, grows) in [
        (
            "a",
            valve.A,
            "Acts in positive direction",
            "Increases at positive",
        ),
        (
            "b",
            valve.B,
            "Acts in negative direction",
            "Decreases at positive",
        ),
    ] {
        let conv = c.add(
            &format!("conv_{side}"),
            TranslationalHydroMechanicalConverter::default()
                .area(AREA)
                .orientation(push),
        );
        let chamber = c.add(
            &format!("chamber_{side}"),
            VariableVolumeChamber::default()
                .area(AREA)
                .orientation(grows)
                .dead_volume(v0),
        );
        c.connect(conv.A, port);
        c.connect(chamber.A, port);
        c.connect(conv.R, rod.M);
        c.connect(conv.C, frame.R);
        c.connect_signal(sensor.P, chamber.P);
    }
    c.connect(stop.R, rod.M);
    c.connect(stop.C, frame.R);
    c.connect(rod.M, friction.R);
    c.connect(friction.C, frame.R);
    c.connect(sensor.R, rod.M);
    c.connect(sensor.C, frame.R);
    // controller
    let reference = Curve::new(
        &[0.0, 0.1, 0.1 + 1e-3, 1.0, 1.0 + 1e-3],
        &[0.0, 0.0, 0.02, 0.02, -0.02],
        Method::Linear,
        Extrapolation::FromLastPoint,
    )?;
    let reference = c.add("reference", Source::new(Signal::Table(reference)));
    let error = c.add("error", PsSubtract::default());
    let gain = c.add("controller", PsGain::default().gain(0.05));
    c.connect_signal(reference.Y, error.I1);
    c.connect_signal(sensor.P, error.I2);
    c.connect_signal(error.O, gain.I);
    c.connect_signal(gain.O, valve.S);
    let opts = SimOptions {
        t1,
        output_step: Some(2e-3),
        ..SimOptions::default()
    };
    Ok(simulate(c.build()?, &opts)?)
}

fn main() -> Result<(), Box<dyn Error>> {
    let r = run(2.0)?;
    std::fs::create_dir_all("out")?;
    std::fs::write(
        "out/closed_loop_circuit_4_way_valve_cust_cyl.csv",
        r.to_csv(&[
            "reference.Y",
            "position.P",
            "valve.A.p",
            "valve.B.p",
            "supply.q",
        ])?,
    )?;
    let t = &r.time;
    let mm = |v: Vec<f64>| v.iter().map(|x| x * 1e3).collect::<Vec<f64>>();
    let reference = mm(r.get("reference.Y").ok_or("no reference")?);
    let x = mm(r.get("position.P").ok_or("no position")?);
    let p_a = r.get_in("valve.A.p", "MPa")?;
    let p_b = r.get_in("valve.B.p", "MPa")?;
    plot(
        Path::new("out/closed_loop_circuit_4_way_valve_cust_cyl.png"),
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
                title: "Cylinder port pressures",
                x_label: "time [s]",
                y_label: "p [MPa]",
                series: vec![Series::new("A", t, &p_a), Series::new("B", t, &p_b)],
            },
        ],
    )?;
    println!(
        "4-way valve, custom cylinder: rod at {:.3} mm, {} steps, {} events",
        x[x.len() - 1],
        r.stats.steps,
        r.stats.roots
    );
    println!(
        "wrote out/closed_loop_circuit_4_way_valve_cust_cyl.csv and out/closed_loop_circuit_4_way_valve_cust_cyl.png"
    );
    Ok(())
}
