//! Hydraulic Flapper-Nozzle Amplifier (manual demo
//! `sh_hydraulic_flapper_nozzle_amplifier`).
//!
//! A flapper-nozzle pilot stage: the supply feeds two control chambers
//! through fixed inlet orifices; each chamber drains through a nozzle whose
//! gap to the flapper is a Variable Orifice, so moving the flapper toward
//! one nozzle raises that chamber's pressure and lowers the other's; the two
//! pressures act on a spring-centred spool through Translational
//! Hydro-Mechanical Converters. The demo model is lost; the values chosen
//! here: a 10 MPa ideal supply; inlet orifices of 1 mm²; nozzles as
//! Variable Orifices of 2 mm² at 0.1 mm opening, each 0.05 mm open at
//! neutral, nozzle 1 opening and nozzle 2 closing as the flapper moves
//! positive; the flapper at 0.04 mm·sin(2π·0.5 Hz·t); 1 cm³ control
//! chambers; converters of 1 cm² pushing the spool from either side; a
//! 50 g spool on a 1e5 N/m spring and a 50 N·s/m damper; Hydraulic Fluid
//! with its default; stop time 2 s. Writes
//! `out/hydraulic_flapper_nozzle_amplifier.{csv,png}`.

use std::error::Error;
use std::path::Path;

use hydro::core::plot::{Panel, Series, plot};
use hydro::core::results::Results;
use hydro::prelude::*;

/// Supply pressure [Pa].
pub const SUPPLY: f64 = 10e6;
/// Inlet orifice area [m^2].
pub const INLET_AREA: f64 = 1e-6;
/// Nozzle area per metre of opening [m^2/m].
pub const NOZZLE_GAIN: f64 = 2e-6 / 1e-4;
/// Nozzle opening at neutral [m].
pub const NOZZLE_OPENING: f64 = 5e-5;
/// Flapper amplitude [m].
pub const FLAPPER: f64 = 4e-5;
/// Converter area [m^2].
pub const PISTON_AREA: f64 = 1e-4;
/// Spool centring spring [N/m].
pub const SPRING: f64 = 1e5;

/// The demo circuit (see the module's documentation for its values).
pub fn circuit() -> Circuit {
    let mut c = Circuit::new();
    let supply_p = c.add("supply_pressure", Source::new(Signal::Constant(SUPPLY)));
    let supply = c.add("supply", IdealHydraulicPressureSource::default());
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", HydraulicFluid::default());
    c.connect_signal(supply_p.Y, supply.S);
    c.connect(supply.T, tank.A);
    let flapper = c.add(
        "flapper",
        Source::new(Signal::Sine {
            amplitude: FLAPPER,
            frequency: 0.5,
            phase: 0.0,
            bias: 0.0,
        }),
    );
    let frame = c.add("frame", MechanicalTranslationalReference);
    let spool = c.add("spool", Mass::default().mass(0.05));
    let spring = c.add("spring", TranslationalSpring::default().k(SPRING));
    let damper = c.add("damper", TranslationalDamper::default().d(50.0));
    let spool_sensor = c.add("spool_sensor", IdealTranslationalMotionSensor::default());
    c.connect(spool.M, spring.R);
    c.connect(spring.C, frame.R);
    c.connect(spool.M, damper.R);
    c.connect(damper.C, frame.R);
    c.connect(spool_sensor.R, spool.M);
    c.connect(spool_sensor.C, frame.R);
    c.connect(fluid.A, supply.P);
    for (side, orientation, push) in [
        (
            "1",
            "Opens in positive direction",
            "Acts in positive direction",
        ),
        (
            "2",
            "Opens in negative direction",
            "Acts in negative direction",
        ),
    ] {
        let inlet = c.add(
            &format!("inlet{side}"),
            FixedOrifice::default().area(INLET_AREA),
        );
        let chamber = c.add(
            &format!("chamber{side}"),
            ConstantVolumeChamber::default().volume((1.0, "cm^3")),
        );
        let nozzle = c.add(
            &format!("nozzle{side}"),
            VariableOrifice::default()
                .area_max((2.0, "mm^2"))
                .opening_max((0.1, "mm"))
                .x0(NOZZLE_OPENING)
                .orientation(orientation),
        );
        let piston = c.add(
            &format!("piston{side}"),
            TranslationalHydroMechanicalConverter::default()
                .area(PISTON_AREA)
                .orientation(push),
        );
        c.connect(supply.P, inlet.A);
        c.connect(inlet.B, chamber.A);
        c.connect(nozzle.A, chamber.A);
        c.connect(nozzle.B, tank.A);
        c.connect_signal(flapper.Y, nozzle.S);
        c.connect(piston.A, chamber.A);
        c.connect(piston.R, spool.M);
        c.connect(piston.C, frame.R);
    }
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
        "out/hydraulic_flapper_nozzle_amplifier.csv",
        r.to_csv(&["flapper.Y", "chamber1.p", "chamber2.p", "spool_sensor.P"])?,
    )?;
    let t = &r.time;
    let flapper = r.get_in("flapper.Y", "1")?;
    let flapper: Vec<f64> = flapper.iter().map(|x| x * 1e3).collect();
    let p1 = r.get_in("chamber1.p", "MPa")?;
    let p2 = r.get_in("chamber2.p", "MPa")?;
    let x = r.get_in("spool_sensor.P", "mm")?;
    plot(
        Path::new("out/hydraulic_flapper_nozzle_amplifier.png"),
        &[
            Panel {
                title: "Flapper",
                x_label: "time [s]",
                y_label: "x [mm]",
                series: vec![Series::new("flapper", t, &flapper)],
            },
            Panel {
                title: "Control pressures",
                x_label: "time [s]",
                y_label: "p [MPa]",
                series: vec![
                    Series::new("chamber 1", t, &p1),
                    Series::new("chamber 2", t, &p2),
                ],
            },
            Panel {
                title: "Spool",
                x_label: "time [s]",
                y_label: "x [mm]",
                series: vec![Series::new("spool", t, &x)],
            },
        ],
    )?;
    let max = |v: &[f64]| v.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    println!(
        "flapper-nozzle: spool stroke up to {:.3} mm for a {:.3} mm flapper, {} steps",
        max(&x),
        FLAPPER * 1e3,
        r.stats.steps
    );
    println!(
        "wrote out/hydraulic_flapper_nozzle_amplifier.csv and out/hydraulic_flapper_nozzle_amplifier.png"
    );
    Ok(())
}
