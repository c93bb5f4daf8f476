//! Hydraulic Closed-Loop Circuit with 2-Way Valve (manual demo
//! `sh_closed_loop_circuit_2_way_valve`).
//!
//! Position control of a double-acting cylinder with a single 2-way valve.
//! A 2-way valve meters one path only, so the neutral position is a balance
//! against a fixed path: here the rod side sits at the supply pressure, the
//! cap side (twice the area) is fed through a fixed orifice and drained by
//! the valve, and the cylinder is at rest when the cap pressure is half the
//! supply, i.e. when the valve passes what the orifice does. The valve is
//! open by 0.42 mm at the start (the manual's value, as its initial
//! opening), so that the circuit starts close to its neutral position. The
//! demo model is lost; the values chosen here: a 10 MPa ideal supply; the
//! 2-Way Directional Valve with the library defaults (50 mm² at 5 mm) and
//! x₀ = 0.42 mm, i.e. 4.2 mm² at neutral; the fixed orifice of the same
//! 4.2 mm²; the cylinder 10 cm² cap, 5 cm² rod side, 0.1 m stroke, starting
//! at mid-stroke; a 10 kg load with 1000 N·s/m of friction; a proportional
//! controller spool = 0.05·(position − reference) (opening the drain
//! retracts the rod); the rod side fed through a 1 cm² line orifice; the
//! reference stepping by +20 mm at 0.2 s; Hydraulic
//! Fluid with its default; stop time 1.5 s. Writes
//! `out/closed_loop_circuit_2_way_valve.{csv,png}`.

use std::error::Error;
use std::path::Path;

use hydro::core::plot::{Panel, Series, plot};
use hydro::core::results::Results;
use hydro::prelude::*;

/// Supply pressure [Pa].
pub const SUPPLY: f64 = 10e6;
/// Reference step [m].
pub const STEP: f64 = 0.02;

/// Builds and runs the demo over `t1` seconds.
pub fn run(t1: f64) -> Result<Results, Box<dyn Error>> {
    let mut c = Circuit::new();
    let supply_p = c.add("supply_pressure", Source::new(Signal::Constant(SUPPLY)));
    let supply = c.add("supply", IdealHydraulicPressureSource::default());
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", HydraulicFluid::default());
    c.connect_signal(supply_p.Y, supply.S);
    c.connect(supply.T, tank.A);
    let feed = c.add("feed", FixedOrifice::default().area((4.2, "mm^2")));
    let valve = c.add("valve", TwoWayDirectionalValve::default().x0((0.42, "mm")));
    let cylinder = c.add(
        "cylinder",
        DoubleActingHydraulicCylinder::default()
            .area_b((5.0, "cm^2"))
            .x0(0.05),
    );
    c.connect(supply.P, feed.A);
    c.connect(feed.B, cylinder.A);
    c.connect(valve.A, cylinder.A);
    c.connect(valve.B, tank.A);
    // the rod-side line: an ideal pressure source directly on a chamber would
    // fix a compressible state (index 2), so the line has a small loss
    let rod_line = c.add("rod_line", FixedOrifice::default().area((1.0, "cm^2")));
    c.connect(supply.P, rod_line.A);
    c.connect(rod_line.B, cylinder.B);
    c.connect(fluid.A, cylinder.A);
    let frame = c.add("frame", MechanicalTranslationalReference);
    let load = c.add("load", Mass::default().mass(10.0));
    let friction = c.add("friction", TranslationalDamper::default().d(1e3));
    let position = c.add("position", IdealTranslationalMotionSensor::default());
    c.connect(cylinder.C, frame.R);
    c.connect(cylinder.R, load.M);
    c.connect(load.M, friction.R);
    c.connect(friction.C, frame.R);
    c.connect(position.R, load.M);
    c.connect(position.C, frame.R);
    let reference = c.add(
        "reference",
        Source::new(Signal::Step {
            time: 0.2,
            before: 0.0,
            after: STEP,
        }),
    );
    let error = c.add("error", PsSubtract::default());
    let gain = c.add("controller", PsGain::default().gain(0.05));
    c.connect_signal(position.P, error.I1);
    c.connect_signal(reference.Y, error.I2);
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
    let r = run(1.5)?;
    std::fs::create_dir_all("out")?;
    std::fs::write(
        "out/closed_loop_circuit_2_way_valve.csv",
        r.to_csv(&[
            "reference.Y",
            "position.P",
            "cylinder.A.p",
            "valve.orifice.q",
        ])?,
    )?;
    let t = &r.time;
    let mm = |v: Vec<f64>| v.iter().map(|x| x * 1e3).collect::<Vec<f64>>();
    let reference = mm(r.get("reference.Y").ok_or("no reference")?);
    let x = mm(r.get("position.P").ok_or("no position")?);
    let p_a = r.get_in("cylinder.A.p", "MPa")?;
    plot(
        Path::new("out/closed_loop_circuit_2_way_valve.png"),
        &[
            Panel {
                title: "Rod displacement from mid-stroke",
                x_label: "time [s]",
                y_label: "x [mm]",
                series: vec![
                    Series::new("reference", t, &reference),
                    Series::new("rod", t, &x),
                ],
            },
            Panel {
                title: "Cap-side pressure",
                x_label: "time [s]",
                y_label: "p [MPa]",
                series: vec![Series::new("chamber A", t, &p_a)],
            },
        ],
    )?;
    println!(
        "2-way valve loop: rod at {:.3} mm, {} steps, {} events",
        x[x.len() - 1],
        r.stats.steps,
        r.stats.roots
    );
    println!(
        "wrote out/closed_loop_circuit_2_way_valve.csv and out/closed_loop_circuit_2_way_valve.png"
    );
    Ok(())
}
