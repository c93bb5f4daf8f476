//! Hydraulic Circuit with Single-Acting Cylinder (manual demo
//! `sh_circuit_sa_cylinder`).
//!
//! An electrically operated 3-way valve, a 2-Position Valve Actuator driving
//! a 3-Way Directional Valve, extends and retracts a single-acting cylinder
//! against a spring that returns it. The demo model is lost; the values
//! chosen here: a 10 MPa ideal pressure supply; the command a 24 V pulse of
//! period 4 s and 50 % width delayed by 0.5 s (energised from 0.5 s to
//! 2.5 s); the actuator with the library defaults (stroke 10 mm, switching
//! on and off in 0.1 s); the valve with a 2 mm² maximum area at 5 mm
//! opening, its P-A path lapped by 5 mm (x_PA0 = −5 mm) and its A-T path
//! open by 5 mm at rest (x_AT0 = 5 mm), so that the retracted actuator
//! vents the cylinder and the extended one pressurises it; the cylinder with
//! the library defaults (10 cm², 0.1 m stroke); the load a 10 kg mass on a
//! 50 kN/m spring and a 2 kN·s/m damper; Hydraulic Fluid with its default;
//! stop time 5 s. Writes `out/circuit_single_acting_cylinder.{csv,png}`.

use std::error::Error;
use std::path::Path;

use hydro::core::plot::{Panel, Series, plot};
use hydro::core::results::Results;
use hydro::prelude::*;

/// Supply pressure [Pa].
pub const SUPPLY: f64 = 10e6;
/// Return spring rate [N/m].
pub const SPRING: f64 = 5e4;

/// The demo circuit (see the module's documentation for its values).
pub fn circuit() -> Circuit {
    let mut c = Circuit::new();
    let supply = c.add("supply_pressure", Source::new(Signal::Constant(SUPPLY)));
    let pump = c.add("supply", IdealHydraulicPressureSource::default());
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", HydraulicFluid::default());
    let command = c.add(
        "command",
        Source::new(Signal::Pulse {
            amplitude: 24.0,
            period: 4.0,
            width: 50.0,
            delay: 0.5,
        }),
    );
    let actuator = c.add("actuator", TwoPositionValveActuator::default());
    let valve = c.add(
        "valve",
        ThreeWayDirectionalValve::default()
            .area_max((2.0, "mm^2"))
            .x0_pa((-5.0, "mm"))
            .x0_at((5.0, "mm")),
    );
    let cylinder = c.add("cylinder", SingleActingHydraulicCylinder::default());
    let load = c.add("load", Mass::default().mass(10.0));
    let spring = c.add("spring", TranslationalSpring::default().k(SPRING));
    let damper = c.add("damper", TranslationalDamper::default().d(2e3));
    let frame = c.add("frame", MechanicalTranslationalReference);
    c.connect_signal(supply.Y, pump.S);
    c.connect(pump.T, tank.A);
    c.connect(pump.P, valve.P);
    c.connect(valve.T, tank.A);
    c.connect(valve.A, cylinder.A);
    c.connect(fluid.A, cylinder.A);
    c.connect_signal(command.Y, actuator.I);
    c.connect_signal(actuator.O, valve.S);
    c.connect(cylinder.C, frame.R);
    c.connect(cylinder.R, load.M);
    c.connect(load.M, spring.R);
    c.connect(spring.C, frame.R);
    c.connect(load.M, damper.R);
    c.connect(damper.C, frame.R);
    c
}

/// The demo's run options over `t1` seconds.
pub fn options(t1: f64) -> SimOptions {
    SimOptions {
        t1,
        output_step: Some(5e-3),
        ..SimOptions::default()
    }
}

/// Builds and runs the demo over `t1` seconds.
pub fn run(t1: f64) -> Result<Results, Box<dyn Error>> {
    Ok(simulate(circuit().build()?, &options(t1))?)
}

fn main() -> Result<(), Box<dyn Error>> {
    let r = run(5.0)?;
    std::fs::create_dir_all("out")?;
    std::fs::write(
        "out/circuit_single_acting_cylinder.csv",
        r.to_csv(&[
            "command.Y",
            "actuator.O",
            "cylinder.A.p",
            "cylinder.P",
            "valve.orifice_pa.q",
            "valve.orifice_at.q",
        ])?,
    )?;
    let t = &r.time;
    let spool = r.get_in("actuator.O", "mm")?;
    let x = r.get_in("cylinder.P", "mm")?;
    let p = r.get_in("cylinder.A.p", "MPa")?;
    let q_pa = r.get_in("valve.orifice_pa.q", "lpm")?;
    let q_at = r.get_in("valve.orifice_at.q", "lpm")?;
    plot(
        Path::new("out/circuit_single_acting_cylinder.png"),
        &[
            Panel {
                title: "Valve spool (actuator push-pin)",
                x_label: "time [s]",
                y_label: "x [mm]",
                series: vec![Series::new("spool", t, &spool)],
            },
            Panel {
                title: "Cylinder rod",
                x_label: "time [s]",
                y_label: "x [mm]",
                series: vec![Series::new("rod", t, &x)],
            },
            Panel {
                title: "Cylinder pressure",
                x_label: "time [s]",
                y_label: "p [MPa]",
                series: vec![Series::new("chamber", t, &p)],
            },
            Panel {
                title: "Valve flows",
                x_label: "time [s]",
                y_label: "q [lpm]",
                series: vec![
                    Series::new("P -> A", t, &q_pa),
                    Series::new("A -> T", t, &q_at),
                ],
            },
        ],
    )?;
    let max = |v: &[f64]| v.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    println!(
        "single-acting cylinder circuit: rod max {:.2} mm, final {:.3} mm, {} steps, {} events",
        max(&x),
        x[x.len() - 1],
        r.stats.steps,
        r.stats.roots
    );
    println!(
        "wrote out/circuit_single_acting_cylinder.csv and out/circuit_single_acting_cylinder.png"
    );
    Ok(())
}
