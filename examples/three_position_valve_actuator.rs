//! 3-Position Valve Actuator (manual demo `sh_3_pos_valve_actuator`).
//!
//! Three 3-Position Valve Actuators with different strokes, switching times
//! and initial positions; A and C start away from neutral and, with no
//! signal at the start, travel to neutral along the switch-off profile. The
//! demo model is lost; the values chosen here: actuator A starts "Extended
//! positive" with a 10 mm stroke, switching in 0.1 s on and 0.2 s off;
//! actuator B starts "Neutral" with 8 mm, 0.15 s and 0.15 s; actuator C
//! starts "Extended negative" with 6 mm, 0.2 s and 0.3 s. All three get the
//! same commands: 24 V on input A from 1 s to 2 s, then 24 V on input B
//! from 3 s to 4 s (one signal at a time, as the manual asks); stop time
//! 5 s. Writes `out/three_position_valve_actuator.{csv,png}`.

use std::error::Error;
use std::path::Path;

use hydro::core::plot::{Panel, Series, plot};
use hydro::core::results::Results;
use hydro::prelude::*;

/// (name, initial position, stroke [m], t_on [s], t_off [s]) of the three actuators.
pub const ACTUATORS: [(&str, &str, f64, f64, f64); 3] = [
    ("act_a", "Extended positive", 0.01, 0.1, 0.2),
    ("act_b", "Neutral", 0.008, 0.15, 0.15),
    ("act_c", "Extended negative", 0.006, 0.2, 0.3),
];

/// 24 V from `from` for one second (a pulse whose period outlasts the run).
fn window(from: f64) -> Signal {
    Signal::Pulse {
        amplitude: 24.0,
        period: 100.0,
        width: 1.0,
        delay: from,
    }
}

/// Builds and runs the demo over `t1` seconds.
pub fn run(t1: f64) -> Result<Results, Box<dyn Error>> {
    let mut c = Circuit::new();
    let a = c.add("command_a", Source::new(window(1.0)));
    let b = c.add("command_b", Source::new(window(3.0)));
    for (name, initial, stroke, t_on, t_off) in ACTUATORS {
        let act = c.add(
            name,
            ThreePositionValveActuator::default()
                .initial(initial)
                .stroke(stroke)
                .t_on(t_on)
                .t_off(t_off),
        );
        c.connect_signal(a.Y, act.A);
        c.connect_signal(b.Y, act.B);
    }
    let opts = SimOptions {
        t1,
        output_step: Some(1e-3),
        ..SimOptions::default()
    };
    Ok(simulate(c.build()?, &opts)?)
}

fn main() -> Result<(), Box<dyn Error>> {
    let r = run(5.0)?;
    std::fs::create_dir_all("out")?;
    std::fs::write(
        "out/three_position_valve_actuator.csv",
        r.to_csv(&[
            "command_a.Y",
            "command_b.Y",
            "act_a.O",
            "act_b.O",
            "act_c.O",
        ])?,
    )?;
    let t = &r.time;
    let xs: Vec<Vec<f64>> = ACTUATORS
        .iter()
        .map(|(name, ..)| r.get_in(&format!("{name}.O"), "mm"))
        .collect::<Result<_, _>>()?;
    let (ua, ub) = (
        r.get("command_a.Y").ok_or("no command A")?,
        r.get("command_b.Y").ok_or("no command B")?,
    );
    plot(
        Path::new("out/three_position_valve_actuator.png"),
        &[
            Panel {
                title: "Commands",
                x_label: "time [s]",
                y_label: "u [V]",
                series: vec![
                    Series::new("input A", t, &ua),
                    Series::new("input B", t, &ub),
                ],
            },
            Panel {
                title: "Push-pin displacements",
                x_label: "time [s]",
                y_label: "x [mm]",
                series: ACTUATORS
                    .iter()
                    .zip(&xs)
                    .map(|((name, ..), x)| Series::new(name, t, x))
                    .collect(),
            },
        ],
    )?;
    println!(
        "3-position valve actuators: {} steps, {} events",
        r.stats.steps, r.stats.roots
    );
    println!(
        "wrote out/three_position_valve_actuator.csv and out/three_position_valve_actuator.png"
    );
    Ok(())
}
