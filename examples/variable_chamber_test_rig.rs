//! Variable Volume Chamber Test Rig (manual demo `sh_variable_chamber_test_rig`).
//!
//! Two variable chambers, each between two equal fixed orifices; a piston
//! driven by an ideal velocity source makes one grow ("Increases at
//! positive") and the other shrink ("Decreases at positive"). Each chamber
//! takes the compressibility flow; the displacement flow A·v is a
//! Translational Hydro-Mechanical Converter's, as the manual splits them.
//! The demo model is lost; the values chosen here: supply 1 MPa, orifices
//! 1e-6 m² (C_D 0.7, Re_cr 12), piston area 5e-4 m², dead volume 1e-4 m³,
//! piston velocity v = 0.01·sin(2πt) m/s, Skydrol LD-4 at 75 °C with 0.5 %
//! trapped air. With equal orifices a still chamber sits at half the
//! supply; moving the piston in the positive direction lowers the growing
//! chamber's pressure and raises the shrinking one's. Writes
//! `out/variable_chamber_test_rig.{csv,png}`.

use std::error::Error;
use std::path::Path;

use hydro::core::component::{Output, Port};
use hydro::core::plot::{Panel, Series, plot};
use hydro::core::results::Results;
use hydro::lib::foundation::domains::{Hydraulic, Translational};
use hydro::prelude::*;

/// Supply pressure [Pa].
pub const P_S: f64 = 1e6;

/// The connection points every chamber branch shares.
struct Rig {
    supply: Port<Hydraulic>,
    tank: Port<Hydraulic>,
    piston: Port<Translational>,
    frame: Port<Translational>,
    x: Output,
}

/// Adds one chamber with its two orifices and its converter; `grows` picks the orientations.
fn chamber_branch(c: &mut Circuit, name: &str, grows: bool, rig: &Rig) {
    let inlet = c.add(&format!("{name}_inlet"), FixedOrifice::default().area(1e-6));
    let outlet = c.add(
        &format!("{name}_outlet"),
        FixedOrifice::default().area(1e-6),
    );
    let chamber = c.add(
        name,
        VariableVolumeChamber::default()
            .orientation(if grows {
                "Increases at positive"
            } else {
                "Decreases at positive"
            })
            .area(5e-4)
            .dead_volume(1e-4)
            .p0(P_S / 2.0),
    );
    let conv = c.add(
        &format!("{name}_converter"),
        TranslationalHydroMechanicalConverter::default()
            .area(5e-4)
            .orientation(if grows {
                "Acts in positive direction"
            } else {
                "Acts in negative direction"
            }),
    );
    c.connect(rig.supply, inlet.A);
    c.connect(inlet.B, chamber.A);
    c.connect(chamber.A, outlet.A);
    c.connect(outlet.B, rig.tank);
    c.connect(conv.A, chamber.A);
    c.connect(conv.R, rig.piston);
    c.connect(conv.C, rig.frame);
    c.connect_signal(rig.x, chamber.P);
}

/// Builds and runs the rig over `t1` seconds.
pub fn run(t1: f64) -> Result<Results, Box<dyn Error>> {
    let mut c = Circuit::new();
    let supply_signal = c.add("supply_pressure", Source::new(Signal::Constant(P_S)));
    let supply = c.add("supply", IdealHydraulicPressureSource::default());
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", HydraulicFluid::default());
    let drive = c.add(
        "drive",
        Source::new(Signal::Sine {
            amplitude: 0.01,
            frequency: 1.0,
            phase: 0.0,
            bias: 0.0,
        }),
    );
    let vs = c.add(
        "velocity_source",
        IdealTranslationalVelocitySource::default(),
    );
    let sensor = c.add("sensor", IdealTranslationalMotionSensor::default());
    let frame = c.add("frame", MechanicalTranslationalReference);
    c.connect_signal(supply_signal.Y, supply.S);
    c.connect(supply.T, tank.A);
    c.connect(fluid.A, supply.P);
    c.connect_signal(drive.Y, vs.S);
    c.connect(vs.C, frame.R);
    c.connect(sensor.R, vs.R);
    c.connect(sensor.C, frame.R);
    let rig = Rig {
        supply: supply.P,
        tank: tank.A,
        piston: vs.R,
        frame: frame.R,
        x: sensor.P,
    };
    chamber_branch(&mut c, "top", true, &rig);
    chamber_branch(&mut c, "bottom", false, &rig);
    let opts = SimOptions {
        t1,
        output_step: Some(2e-3),
        rtol: 1e-6,
        atol: 1e-9,
        ..SimOptions::default()
    };
    Ok(simulate(c.build()?, &opts)?)
}

fn main() -> Result<(), Box<dyn Error>> {
    let r = run(3.0)?;
    let (top, bottom) = (r.get_in("top.p", "MPa")?, r.get_in("bottom.p", "MPa")?);
    let x = r.get_in("sensor.P", "mm")?;
    std::fs::create_dir_all("out")?;
    std::fs::write(
        "out/variable_chamber_test_rig.csv",
        r.to_csv(&[
            "sensor.P",
            "sensor.V",
            "top.p",
            "bottom.p",
            "top_inlet.q",
            "top_outlet.q",
        ])?,
    )?;
    plot(
        Path::new("out/variable_chamber_test_rig.png"),
        &[
            Panel {
                title: "Chamber pressures",
                x_label: "time [s]",
                y_label: "p [MPa]",
                series: vec![
                    Series::new("growing chamber (top)", &r.time, &top),
                    Series::new("shrinking chamber (bottom)", &r.time, &bottom),
                ],
            },
            Panel {
                title: "Piston displacement",
                x_label: "time [s]",
                y_label: "x [mm]",
                series: vec![Series::new("x", &r.time, &x)],
            },
        ],
    )?;
    let range = |v: &[f64]| {
        let lo = v.iter().cloned().fold(f64::INFINITY, f64::min);
        let hi = v.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        (lo, hi)
    };
    let (t_lo, t_hi) = range(&top);
    let (b_lo, b_hi) = range(&bottom);
    println!(
        "variable chamber test rig: top {t_lo:.4}..{t_hi:.4} MPa, bottom {b_lo:.4}..{b_hi:.4} MPa, {} steps",
        r.stats.steps
    );
    println!("wrote out/variable_chamber_test_rig.csv and out/variable_chamber_test_rig.png");
    Ok(())
}
