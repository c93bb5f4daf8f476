//! Power Unit with Pressure Reducing Valve (manual demo
//! `sh_power_unit_pressure_red_valve`).
//!
//! A power unit supplies a branch whose pressure a Pressure Reducing Valve
//! holds down: the valve is open while the outlet is below its 2 MPa
//! setting (the manual's value), starts closing there and is closed at the
//! setting plus its regulation range. The demo model is lost; the values
//! chosen here: the power unit as an ideal pressure source rising from 0 to
//! 10 MPa over 2 s and held; the reducing valve with its setting at 2 MPa,
//! the rest library defaults (1 cm², 0.5 MPa range); the branch a 0.1 l
//! line volume (Constant Volume Chamber) and a consumer of 2 mm² (Fixed
//! Orifice) to the tank; Hydraulic Fluid with its default; stop time 3 s.
//! Writes `out/power_unit_pressure_red_valve.{csv,png}`.

use std::error::Error;
use std::path::Path;

use hydro::core::plot::{Panel, Series, plot};
use hydro::core::results::Results;
use hydro::core::table::{Curve, Extrapolation, Method};
use hydro::prelude::*;

/// The valve's pressure setting [Pa].
pub const SETTING: f64 = 20e5;
/// Consumer orifice area [m^2].
pub const CONSUMER: f64 = 2e-6;

/// Builds and runs the demo over `t1` seconds.
pub fn run(t1: f64) -> Result<Results, Box<dyn Error>> {
    let mut c = Circuit::new();
    let ramp = Curve::new(
        &[0.0, 2.0],
        &[0.0, 10e6],
        Method::Linear,
        Extrapolation::FromLastPoint,
    )?;
    let unit_p = c.add("unit_pressure", Source::new(Signal::Table(ramp)));
    let unit = c.add("power_unit", IdealHydraulicPressureSource::default());
    let tank = c.add("tank", HydraulicReference);
    let fluid = c.add("fluid", HydraulicFluid::default());
    let prv = c.add(
        "reducing_valve",
        PressureReducingValve::default().p_set(SETTING),
    );
    let line = c.add("line", ConstantVolumeChamber::default().volume((0.1, "l")));
    let consumer = c.add("consumer", FixedOrifice::default().area(CONSUMER));
    c.connect_signal(unit_p.Y, unit.S);
    c.connect(unit.T, tank.A);
    c.connect(unit.P, prv.A);
    c.connect(prv.B, line.A);
    c.connect(prv.B, consumer.A);
    c.connect(consumer.B, tank.A);
    c.connect(fluid.A, line.A);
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
        "out/power_unit_pressure_red_valve.csv",
        r.to_csv(&["power_unit.P.p", "line.p", "consumer.q"])?,
    )?;
    let t = &r.time;
    let p_up = r.get_in("power_unit.P.p", "MPa")?;
    let p_down = r.get_in("line.p", "MPa")?;
    let q = r.get_in("consumer.q", "lpm")?;
    plot(
        Path::new("out/power_unit_pressure_red_valve.png"),
        &[
            Panel {
                title: "Pressures",
                x_label: "time [s]",
                y_label: "p [MPa]",
                series: vec![
                    Series::new("power unit (upstream)", t, &p_up),
                    Series::new("reduced branch", t, &p_down),
                ],
            },
            Panel {
                title: "Consumer flow",
                x_label: "time [s]",
                y_label: "q [lpm]",
                series: vec![Series::new("consumer", t, &q)],
            },
        ],
    )?;
    println!(
        "pressure reducing valve: branch at {:.3} MPa with {:.1} MPa upstream, {} steps, {} events",
        p_down[p_down.len() - 1],
        p_up[p_up.len() - 1],
        r.stats.steps,
        r.stats.roots
    );
    println!(
        "wrote out/power_unit_pressure_red_valve.csv and out/power_unit_pressure_red_valve.png"
    );
    Ok(())
}
