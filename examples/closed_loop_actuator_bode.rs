//! The Closed-Loop Electrohydraulic Actuator linearised where it settles:
//! the demo run to 2 s (the rod held at 50 mm), the circuit linearised
//! there from the reference to the rod position, its modes printed and its
//! Bode plot written to `out/closed_loop_actuator_bode.{csv,png}` (the one
//! in the README is `docs/closed_loop_actuator_bode.png`, a copy). Modes
//! are frozen at the operating point (the valve's orifices, the pump's
//! regulation), so the model is the small-signal one around it.

use std::error::Error;
use std::path::Path;

use hydro::core::network::{OperatingPoint, linearize};

#[allow(dead_code)]
#[path = "closed_loop_actuator.rs"]
mod demo;

fn main() -> Result<(), Box<dyn Error>> {
    let run = demo::run(2.0)?;
    let point = OperatingPoint::from_results(&run, 2.0)?;
    let mut net = demo::circuit().build()?;
    let lin = linearize(&mut net, &point, &["reference"], &["position.P"])?;
    println!("modes at the settled position (rad/s, damping ratio):");
    for m in lin.modes()? {
        let states: Vec<String> = m
            .dominant
            .iter()
            .map(|(s, p)| format!("{s} {p:.2}"))
            .collect();
        println!(
            "  {:>12.4e} {:+12.4e}j   w_n {:>10.3e}   zeta {:>7.4}   {}",
            m.value.re,
            m.value.im,
            m.natural_frequency,
            m.damping,
            states.join(", ")
        );
    }
    let freqs: Vec<f64> = (0..=200)
        .map(|k| 10f64.powf(-1.0 + 4.0 * k as f64 / 200.0))
        .collect();
    let bode = lin.bode(0, 0, &freqs)?;
    std::fs::create_dir_all("out")?;
    std::fs::write("out/closed_loop_actuator_bode.csv", bode.to_csv())?;
    bode.plot(Path::new("out/closed_loop_actuator_bode.png"))?;
    println!("wrote out/closed_loop_actuator_bode.csv and out/closed_loop_actuator_bode.png");
    Ok(())
}
