//! 2-Position Valve Actuator (manual demo `sh_2_pos_valve_actuator`).
//!
//! Two 2-Position Valve Actuators driven by one pulse generator: the first
//! starts retracted, the second extended. The actuators start extending at
//! 1 s, but the second one first retracts from 0.01 m to zero, since it was
//! initially extended and no signal keeps it there (the manual's words). The
//! demo model is lost; the values chosen here: a 24 V pulse of period 2 s
//! and 50 % width delayed by 1 s (on from 1 s to 2 s and from 3 s to 4 s);
//! both actuators with the library's stroke (10 mm) and nominal signal
//! (24 V), switching on in 0.2 s and off in 0.3 s; stop time 4 s. Writes
//! `out/two_position_valve_actuator.{csv,png}`.

use std::error::Error;
use std::path::Path;

use hydro::core::plot::{Panel, Series, plot};
use hydro::core::results::Results;
use hydro::prelude::*;

/// Switching-on time [s].
pub const T_ON: f64 = 0.2;
/// Switching-off time [s].
pub const T_OFF: f64 = 0.3;

/// Builds and runs the demo over `t1` seconds.
pub fn run(t1: f64) -> Result<Results, Box<dyn Error>> {
    let mut c = Circuit::new();
    let command = c.add(
        "command",
        Source::new(Signal::Pulse {
            amplitude: 24.0,
            period: 2.0,
            width: 50.0,
            delay: 1.0,
        }),
    );
    let actuator = |initial: &str| {
        TwoPositionValveActuator::default()
            .t_on(T_ON)
            .t_off(T_OFF)
            .initial(initial)
    };
    let retracted = c.add("retracted", actuator("Retracted"));
    let extended = c.add("extended", actuator("Extended"));
    c.connect_signal(command.Y, retracted.I);
    c.connect_signal(command.Y, extended.I);
    let opts = SimOptions {
        t1,
        output_step: Some(1e-3),
        ..SimOptions::default()
    };
    Ok(simulate(c.build()?, &opts)?)
}

fn main() -> Result<(), Box<dyn Error>> {
    let r = run(4.0)?;
    std::fs::create_dir_all("out")?;
    std::fs::write(
        "out/two_position_valve_actuator.csv",
        r.to_csv(&["command.Y", "retracted.O", "extended.O"])?,
    )?;
    let t = &r.time;
    let first = r.get_in("retracted.O", "mm")?;
    let second = r.get_in("extended.O", "mm")?;
    let command = r.get("command.Y").ok_or("no command")?;
    plot(
        Path::new("out/two_position_valve_actuator.png"),
        &[
            Panel {
                title: "Command",
                x_label: "time [s]",
                y_label: "u [V]",
                series: vec![Series::new("pulse", t, &command)],
            },
            Panel {
                title: "Push-pin displacements",
                x_label: "time [s]",
                y_label: "x [mm]",
                series: vec![
                    Series::new("started retracted", t, &first),
                    Series::new("started extended", t, &second),
                ],
            },
        ],
    )?;
    println!(
        "2-position valve actuators: {} steps, {} events",
        r.stats.steps, r.stats.roots
    );
    println!("wrote out/two_position_valve_actuator.csv and out/two_position_valve_actuator.png");
    Ok(())
}
