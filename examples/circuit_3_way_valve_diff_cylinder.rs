//! Hydraulic Circuit with 3-Way Valve and Differential Cylinder (manual demo
//! `sh_circuit_3_way_valve_diff_cylinder`).
//!
//! A 3-way valve switches a differential cylinder between the conventional
//! connection (rod side to tank) and the differential, regenerative one
//! (rod side to the cap line): with the same pump flow q the rod extends at
//! q/A_A in the first and at q/(A_A − A_B) in the second, with the force
//! reduced to p·(A_A − A_B). The demo model is lost; the values chosen
//! here: the pump an ideal flow rate source of 6 lpm into the cap line; the
//! valve a 3-Way Directional Valve with the library defaults (50 mm² at
//! 5 mm), its P port on the cap line, A on the rod side, T to the tank, the
//! spool at −5 mm (A-T open: conventional) until 1.5 s and at +5 mm (P-A
//! open: differential) after 1.52 s; the cylinder 10 cm² cap, 5 cm² rod
//! side, 0.5 m stroke, the rest library defaults; a 10 kg load with
//! 1000 N·s/m of viscous friction; Hydraulic Fluid with its default; stop
//! time 3 s. Writes `out/circuit_3_way_valve_diff_cylinder.{csv,png}`.

use std::error::Error;
use std::path::Path;

use hydro::core::plot::{Panel, Series, plot};
use hydro::core::results::Results;
use hydro::core::table::{Curve, Extrapolation, Method};
use hydro::prelude::*;

/// Pump flow [m^3/s].
pub const PUMP_FLOW: f64 = 1e-4;
/// Cap-side piston area [m^2].
pub const AREA_A: f64 = 1e-3;
/// Rod-side piston area [m^2].
pub const AREA_B: f64 = 5e-4;
/// Load viscous friction [N·s/m].
pub const FRICTION: f64 = 1e3;

/// Builds and runs the demo over `t1` seconds.
pub fn run(t1: f64) -> Result<Results, Box<dyn Error>> {
    let mut c = Circuit::new();
    let flow = c.add("pump_flow", Source::new(Signal::Constant(PUMP_FLOW)));
    let pump = c.add("pump", IdealHydraulicFlowRateSource::default());
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", HydraulicFluid::default());
    let spool = Curve::new(
        &[0.0, 1.5, 1.52],
        &[-5e-3, -5e-3, 5e-3],
        Method::Linear,
        Extrapolation::FromLastPoint,
    )?;
    let command = c.add("spool_command", Source::new(Signal::Table(spool)));
    let valve = c.add("valve", ThreeWayDirectionalValve::default());
    let cylinder = c.add(
        "cylinder",
        DoubleActingHydraulicCylinder::default()
            .area_a(AREA_A)
            .area_b(AREA_B)
            .stroke(0.5),
    );
    c.connect_signal(flow.Y, pump.S);
    c.connect(pump.T, tank.A);
    c.connect(pump.P, cylinder.A);
    c.connect(valve.P, cylinder.A);
    c.connect(valve.A, cylinder.B);
    c.connect(valve.T, tank.A);
    c.connect(fluid.A, cylinder.A);
    c.connect_signal(command.Y, valve.S);
    let frame = c.add("frame", MechanicalTranslationalReference);
    let load = c.add("load", Mass::default().mass(10.0));
    let friction = c.add("friction", TranslationalDamper::default().d(FRICTION));
    let rod = c.add("rod_sensor", IdealTranslationalMotionSensor::default());
    c.connect(cylinder.C, frame.R);
    c.connect(cylinder.R, load.M);
    c.connect(load.M, friction.R);
    c.connect(friction.C, frame.R);
    c.connect(rod.R, load.M);
    c.connect(rod.C, frame.R);
    let opts = SimOptions {
        t1,
        output_step: Some(2e-3),
        ..SimOptions::default()
    };
    Ok(simulate(c.build()?, &opts)?)
}

fn main() -> Result<(), Box<dyn Error>> {
    let r = run(3.0)?;
    std::fs::create_dir_all("out")?;
    std::fs::write(
        "out/circuit_3_way_valve_diff_cylinder.csv",
        r.to_csv(&[
            "spool_command.Y",
            "rod_sensor.P",
            "rod_sensor.V",
            "cylinder.A.p",
            "cylinder.B.p",
        ])?,
    )?;
    let t = &r.time;
    let x = r.get_in("rod_sensor.P", "mm")?;
    let v = r.get("rod_sensor.V").ok_or("no rod speed")?;
    let p_a = r.get_in("cylinder.A.p", "MPa")?;
    let p_b = r.get_in("cylinder.B.p", "MPa")?;
    plot(
        Path::new("out/circuit_3_way_valve_diff_cylinder.png"),
        &[
            Panel {
                title: "Rod position",
                x_label: "time [s]",
                y_label: "x [mm]",
                series: vec![Series::new("rod", t, &x)],
            },
            Panel {
                title: "Rod speed (conventional, then differential)",
                x_label: "time [s]",
                y_label: "v [m/s]",
                series: vec![Series::new("rod", t, &v)],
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
    println!(
        "3-way valve, differential cylinder: rod at {:.1} mm, {} steps, {} events",
        x[x.len() - 1],
        r.stats.steps,
        r.stats.roots
    );
    println!(
        "wrote out/circuit_3_way_valve_diff_cylinder.csv and out/circuit_3_way_valve_diff_cylinder.png"
    );
    Ok(())
}
