//! Double-Acting Hydraulic Cylinder with Flexible Clamping (manual demo
//! `sh_cylinder_da_flexible_clamping`).
//!
//! A double-acting cylinder whose case is mounted on a compliant structure,
//! a spring and a damper between the case (port C) and the ground, drives a
//! load with viscous friction against a constant 400 N load, in a forward
//! and a return stroke. The demo model is lost; the values chosen here: a
//! 10 MPa ideal pressure supply and a 4-Way Directional Valve with the
//! library defaults (50 mm² at 5 mm), its spool at +0.1 mm from 0.1 s to
//! 1 s and at −0.1 mm from 1.2 s to 2.1 s (20 ms ramps); the cylinder with
//! a 10 cm² cap and a 5 cm² rod-side area, the rest library defaults; the
//! clamping 1e5 N/m and 1000 N·s/m; a 10 kg load with 2000 N·s/m of viscous
//! friction; the 400 N load opposing extension (an Ideal Force Source);
//! Hydraulic Fluid with its default; stop time 2.5 s. Writes
//! `out/cylinder_da_flexible_clamping.{csv,png}`.

use std::error::Error;
use std::path::Path;

use hydro::core::plot::{Panel, Series, plot};
use hydro::core::results::Results;
use hydro::core::table::{Curve, Extrapolation, Method};
use hydro::prelude::*;

/// Clamping stiffness [N/m].
pub const CLAMP_STIFFNESS: f64 = 1e5;
/// Load viscous friction [N·s/m].
pub const LOAD_FRICTION: f64 = 2e3;
/// The constant load [N].
pub const LOAD: f64 = 400.0;

/// Builds and runs the demo over `t1` seconds.
pub fn run(t1: f64) -> Result<Results, Box<dyn Error>> {
    let mut c = Circuit::new();
    let supply_p = c.add("supply_pressure", Source::new(Signal::Constant(10e6)));
    let supply = c.add("supply", IdealHydraulicPressureSource::default());
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", HydraulicFluid::default());
    let spool = Curve::new(
        &[0.0, 0.1, 0.12, 1.0, 1.02, 1.2, 1.22, 2.1, 2.12],
        &[0.0, 0.0, 1e-4, 1e-4, 0.0, 0.0, -1e-4, -1e-4, 0.0],
        Method::Linear,
        Extrapolation::FromLastPoint,
    )?;
    let command = c.add("spool_command", Source::new(Signal::Table(spool)));
    let valve = c.add("valve", FourWayDirectionalValve::default());
    let cylinder = c.add(
        "cylinder",
        DoubleActingHydraulicCylinder::default().area_b((5.0, "cm^2")),
    );
    c.connect_signal(supply_p.Y, supply.S);
    c.connect(supply.T, tank.A);
    c.connect(supply.P, valve.P);
    c.connect(valve.T, tank.A);
    c.connect(valve.A, cylinder.A);
    c.connect(valve.B, cylinder.B);
    c.connect(fluid.A, cylinder.A);
    c.connect_signal(command.Y, valve.S);
    // flexible clamping of the case
    let frame = c.add("frame", MechanicalTranslationalReference);
    let clamp_k = c.add(
        "clamp_spring",
        TranslationalSpring::default().k(CLAMP_STIFFNESS),
    );
    let clamp_d = c.add("clamp_damper", TranslationalDamper::default().d(1e3));
    c.connect(cylinder.C, clamp_k.R);
    c.connect(cylinder.C, clamp_d.R);
    c.connect(clamp_k.C, frame.R);
    c.connect(clamp_d.C, frame.R);
    // load
    let load = c.add("load", Mass::default().mass(10.0));
    let friction = c.add("friction", TranslationalDamper::default().d(LOAD_FRICTION));
    let force = c.add("load_force", Source::new(Signal::Constant(-LOAD)));
    let opposing = c.add("opposing_load", IdealForceSource::default());
    c.connect(cylinder.R, load.M);
    c.connect(load.M, friction.R);
    c.connect(friction.C, frame.R);
    c.connect(opposing.R, load.M);
    c.connect(opposing.C, frame.R);
    c.connect_signal(force.Y, opposing.S);
    // sensors: rod (absolute) and case
    let rod = c.add("rod_sensor", IdealTranslationalMotionSensor::default());
    let case = c.add("case_sensor", IdealTranslationalMotionSensor::default());
    c.connect(rod.R, load.M);
    c.connect(rod.C, frame.R);
    c.connect(case.R, cylinder.C);
    c.connect(case.C, frame.R);
    let opts = SimOptions {
        t1,
        output_step: Some(2e-3),
        ..SimOptions::default()
    };
    Ok(simulate(c.build()?, &opts)?)
}

fn main() -> Result<(), Box<dyn Error>> {
    let r = run(2.5)?;
    std::fs::create_dir_all("out")?;
    std::fs::write(
        "out/cylinder_da_flexible_clamping.csv",
        r.to_csv(&[
            "spool_command.Y",
            "rod_sensor.P",
            "case_sensor.P",
            "cylinder.A.p",
            "cylinder.B.p",
        ])?,
    )?;
    let t = &r.time;
    let rod = r.get_in("rod_sensor.P", "mm")?;
    let case = r.get_in("case_sensor.P", "mm")?;
    let p_a = r.get_in("cylinder.A.p", "MPa")?;
    let p_b = r.get_in("cylinder.B.p", "MPa")?;
    plot(
        Path::new("out/cylinder_da_flexible_clamping.png"),
        &[
            Panel {
                title: "Rod and case positions",
                x_label: "time [s]",
                y_label: "x [mm]",
                series: vec![
                    Series::new("rod (absolute)", t, &rod),
                    Series::new("case (clamping deflection)", t, &case),
                ],
            },
            Panel {
                title: "Chamber pressures",
                x_label: "time [s]",
                y_label: "p [MPa]",
                series: vec![
                    Series::new("A (cap)", t, &p_a),
                    Series::new("B (rod side)", t, &p_b),
                ],
            },
        ],
    )?;
    let max = |v: &[f64]| v.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    println!(
        "flexible clamping: rod stroke {:.2} mm, case deflection up to {:.3} mm, {} steps, {} events",
        max(&rod),
        max(&case.iter().map(|x| x.abs()).collect::<Vec<_>>()),
        r.stats.steps,
        r.stats.roots
    );
    println!(
        "wrote out/cylinder_da_flexible_clamping.csv and out/cylinder_da_flexible_clamping.png"
    );
    Ok(())
}
