//! A sine and a pulse through PS Gain blocks: the signal sources, the solver's
//! handling of source edges (hit exactly as stop times), CSV and plot output.
//! Writes `out/signals.{csv,png}`.

use std::error::Error;
use std::path::Path;

use hydro::core::plot::{Panel, Series, plot};
use hydro::prelude::*;

fn main() -> Result<(), Box<dyn Error>> {
    let mut c = Circuit::new();
    let sine = c.add(
        "sine",
        Source::new(Signal::Sine {
            amplitude: 1.0,
            frequency: 2.0,
            phase: 0.0,
            bias: 0.0,
        }),
    );
    let pulse = c.add(
        "pulse",
        Source::new(Signal::Pulse {
            amplitude: 1.0,
            period: 0.5,
            width: 30.0,
            delay: 0.1,
        }),
    );
    let g1 = c.add("gain_sine", PsGain::default().gain(2.5));
    let g2 = c.add("gain_pulse", PsGain::default().gain(-1.5));
    c.connect_signal(sine.Y, g1.I);
    c.connect_signal(pulse.Y, g2.I);
    let r = simulate(
        c.build()?,
        &SimOptions {
            t1: 2.0,
            output_step: Some(2e-3),
            ..SimOptions::default()
        },
    )?;
    std::fs::create_dir_all("out")?;
    std::fs::write(
        "out/signals.csv",
        r.to_csv(&["sine.Y", "gain_sine.O", "pulse.Y", "gain_pulse.O"])?,
    )?;
    let get = |n: &str| r.get(n).ok_or(format!("no signal {n}"));
    let (s, gs, p, gp) = (
        get("sine.Y")?,
        get("gain_sine.O")?,
        get("pulse.Y")?,
        get("gain_pulse.O")?,
    );
    plot(
        Path::new("out/signals.png"),
        &[
            Panel {
                title: "Sine through PS Gain (K = 2.5)",
                x_label: "time [s]",
                y_label: "signal [1]",
                series: vec![
                    Series::new("sine", &r.time, &s),
                    Series::new("gain output", &r.time, &gs),
                ],
            },
            Panel {
                title: "Pulse through PS Gain (K = -1.5)",
                x_label: "time [s]",
                y_label: "signal [1]",
                series: vec![
                    Series::new("pulse", &r.time, &p),
                    Series::new("gain output", &r.time, &gp),
                ],
            },
        ],
    )?;
    println!(
        "signals: {} output points, {} steps; wrote out/signals.csv and out/signals.png",
        r.time.len(),
        r.stats.steps
    );
    Ok(())
}
