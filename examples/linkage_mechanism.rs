//! Linkage Mechanism (manual demo `sh_linkage_mechanism`).
//!
//! Four Lever blocks in the three configurations the manual describes,
//! chained into one linkage: L_1 and L_4 with the fulcrum at an end (node A
//! on the frame), L_2 a summing lever (no node grounded), L_3 with the
//! fulcrum in the middle (node C on the frame). The demo model is lost; the
//! values chosen here: input 1 an ideal velocity source of
//! 0.1·sin(2π·1 Hz·t) m/s at L_1.B, input 2 a constant 0.02 m/s at L_2.B;
//! L_1.C drives L_2.A, L_2.C drives L_3.B, L_3.A drives L_4.B, and L_4.C
//! carries the load, a 200 N·s/m damper to the frame; arms (AC, BC): L_1
//! (0.1, 0.3) m, L_2 (0.2, 0.2) m, L_3 (0.3, 0.1) m, L_4 (0.2, 0.2) m; stop
//! time 2 s. By the manual's kinematics the output speed is
//! v = 0.5·(−3)·(0.5·0.25·v₁ + 0.5·v₂) = −0.1875·v₁ − 0.75·v₂. Writes
//! `out/linkage_mechanism.{csv,png}`.

use std::error::Error;
use std::f64::consts::PI;
use std::path::Path;

use hydro::core::plot::{Panel, Series, plot};
use hydro::core::results::Results;
use hydro::prelude::*;

/// Input 1's speed at `t` [m/s].
pub fn input1(t: f64) -> f64 {
    0.1 * (2.0 * PI * t).sin()
}
/// Input 2's speed [m/s].
pub const INPUT2: f64 = 0.02;
/// Load damping [N·s/m].
pub const LOAD_DAMPING: f64 = 200.0;

/// Builds and runs the demo over `t1` seconds.
pub fn run(t1: f64) -> Result<Results, Box<dyn Error>> {
    let mut c = Circuit::new();
    let frame = c.add("frame", MechanicalTranslationalReference);
    let s1 = c.add(
        "input1_speed",
        Source::new(Signal::Sine {
            amplitude: 0.1,
            frequency: 1.0,
            phase: 0.0,
            bias: 0.0,
        }),
    );
    let s2 = c.add("input2_speed", Source::new(Signal::Constant(INPUT2)));
    let in1 = c.add("input1", IdealTranslationalVelocitySource::default());
    let in2 = c.add("input2", IdealTranslationalVelocitySource::default());
    c.connect_signal(s1.Y, in1.S);
    c.connect_signal(s2.Y, in2.S);
    c.connect(in1.C, frame.R);
    c.connect(in2.C, frame.R);
    let lever = |ac: f64, bc: f64| Lever::default().l_ac(ac).l_bc(bc);
    let l1 = c.add("L_1", lever(0.1, 0.3));
    let l2 = c.add("L_2", lever(0.2, 0.2));
    let l3 = c.add("L_3", lever(0.3, 0.1));
    let l4 = c.add("L_4", lever(0.2, 0.2));
    // L_1: fulcrum at A
    c.connect(l1.A, frame.R);
    c.connect(l1.B, in1.R);
    // L_2: summing lever
    c.connect(l2.A, l1.C);
    c.connect(l2.B, in2.R);
    // L_3: fulcrum in the middle
    c.connect(l3.C, frame.R);
    c.connect(l3.B, l2.C);
    // L_4: fulcrum at A, carrying the load at C
    c.connect(l4.A, frame.R);
    c.connect(l4.B, l3.A);
    let load = c.add("load", TranslationalDamper::default().d(LOAD_DAMPING));
    c.connect(load.R, l4.C);
    c.connect(load.C, frame.R);
    let out = c.add("output_sensor", IdealTranslationalMotionSensor::default());
    c.connect(out.R, l4.C);
    c.connect(out.C, frame.R);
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
        "out/linkage_mechanism.csv",
        r.to_csv(&[
            "input1_speed.Y",
            "input2_speed.Y",
            "output_sensor.V",
            "output_sensor.P",
        ])?,
    )?;
    let t = &r.time;
    let v1 = r.get("input1_speed.Y").ok_or("no input 1")?;
    let v2 = r.get("input2_speed.Y").ok_or("no input 2")?;
    let v = r.get("output_sensor.V").ok_or("no output")?;
    let x = r.get_in("output_sensor.P", "mm")?;
    plot(
        Path::new("out/linkage_mechanism.png"),
        &[
            Panel {
                title: "Speeds",
                x_label: "time [s]",
                y_label: "v [m/s]",
                series: vec![
                    Series::new("input 1", t, &v1),
                    Series::new("input 2", t, &v2),
                    Series::new("output (L_4.C)", t, &v),
                ],
            },
            Panel {
                title: "Output position",
                x_label: "time [s]",
                y_label: "x [mm]",
                series: vec![Series::new("L_4.C", t, &x)],
            },
        ],
    )?;
    println!(
        "linkage: output at {:.2} mm after 2 s, {} steps",
        x[x.len() - 1],
        r.stats.steps
    );
    println!("wrote out/linkage_mechanism.csv and out/linkage_mechanism.png");
    Ok(())
}
