//! Constant Volume Chamber Test Rig (manual demo `sh_constant_chamber_test_rig`).
//!
//! A chamber between two linear hydraulic resistances, under an abrupt
//! 0 -> 5 MPa pressure step at t = 0.01 s. The chamber is the manual's metal
//! pipe: 0.03 m inner and 0.036 m outer diameter, 16.5 m long. Values this
//! example chooses (the demo model is lost): both resistances 1e10 Pa·s/m^3,
//! fluid bulk modulus 8e8 Pa, trapped air 0.005 where air is on, and for the
//! compliant wall a steel pipe (E_M = 2.1e11 Pa, Poisson 0.3):
//! K_p = d/E_M·((D²+d²)/(D²−d²) + ν) = 8.35e-13 m/Pa, τ = 0.01 s.
//!
//! The rigid, air-free case has the analytic solution (node balance
//! C·dp/dt = (p_s − p)/R − p/R, C = V/E):
//!   p(t) = p_s/2·(1 − exp(−2(t − t_s)/(R·C))),
//! the reference the manual's Transfer Fcn provides; it is plotted beside the
//! four regimes. Writes `out/constant_chamber_test_rig.{csv,png}`.

use std::error::Error;
use std::path::Path;

use hydro::core::plot::{Panel, Series, plot};
use hydro::core::results::Results;
use hydro::prelude::*;

/// Step time [s], source pressure [Pa], resistance [Pa·s/m^3], bulk modulus [Pa].
pub const T_STEP: f64 = 0.01;
/// Source pressure after the step [Pa].
pub const P_S: f64 = 5e6;
/// Each resistance [Pa·s/m^3].
pub const R: f64 = 1e10;
/// Liquid bulk modulus [Pa].
pub const E: f64 = 8e8;
/// Pipe inner diameter and length [m].
pub const D: f64 = 0.03;
/// Pipe length [m].
pub const L: f64 = 16.5;

/// Builds and runs one regime.
pub fn run(compliant: bool, air: f64) -> Result<Results, Box<dyn Error>> {
    let mut c = Circuit::new();
    let step = c.add(
        "step",
        Source::new(Signal::Step {
            time: T_STEP,
            before: 0.0,
            after: P_S,
        }),
    );
    let src = c.add("source", IdealHydraulicPressureSource::default());
    let r1 = c.add("r1", LinearHydraulicResistance::default().resistance(R));
    let r2 = c.add("r2", LinearHydraulicResistance::default().resistance(R));
    let chamber = c.add(
        "chamber",
        ConstantVolumeChamber::default()
            .spec("By length and diameter")
            .wall(if compliant { "Compliant" } else { "Rigid" })
            .d0((30.0, "mm"))
            .length(L)
            .kp(8.35e-13)
            .tau(0.01),
    );
    let fluid = c.add(
        "fluid",
        CustomHydraulicFluid::default()
            .bulk_modulus(E)
            .trapped_air(air),
    );
    let g1 = c.add("ground1", HydraulicReference);
    let g2 = c.add("ground2", HydraulicReference);
    c.connect_signal(step.Y, src.S);
    c.connect(src.T, g1.A);
    c.connect(src.P, r1.A);
    c.connect(r1.B, chamber.A);
    c.connect(r1.B, r2.A);
    c.connect(r2.B, g2.A);
    c.connect(fluid.A, chamber.A);
    let net = c.build()?;
    let opts = SimOptions {
        t1: 0.5,
        output_step: Some(1e-3),
        rtol: 1e-6,
        atol: 1e-3,
        ..SimOptions::default()
    };
    Ok(simulate(net, &opts)?)
}

/// The analytic rigid, air-free chamber pressure [Pa].
pub fn analytic(t: f64) -> f64 {
    let c = std::f64::consts::PI * D * D / 4.0 * L / E;
    if t < T_STEP {
        0.0
    } else {
        P_S / 2.0 * (1.0 - (-2.0 * (t - T_STEP) / (R * c)).exp())
    }
}

fn main() -> Result<(), Box<dyn Error>> {
    let cases = [
        ("rigid, no air", false, 0.0),
        ("rigid, air 0.005", false, 0.005),
        ("compliant, no air", true, 0.0),
        ("compliant, air 0.005", true, 0.005),
    ];
    let mut runs = Vec::new();
    for (label, compliant, air) in cases {
        runs.push((label, run(compliant, air)?));
    }
    let time = runs[0].1.time.clone();
    let exact: Vec<f64> = time.iter().map(|t| analytic(*t) / 1e6).collect();
    let mut csv = String::from("time [s],analytic [MPa]");
    for (label, _) in &runs {
        csv.push_str(&format!(",{label} [MPa]"));
    }
    csv.push('\n');
    let series: Vec<Vec<f64>> = runs
        .iter()
        .map(|(_, r)| r.get_in("chamber.p", "MPa"))
        .collect::<Result<_, _>>()?;
    for (k, t) in time.iter().enumerate() {
        csv.push_str(&format!("{t:e},{:e}", exact[k]));
        for s in &series {
            csv.push_str(&format!(",{:e}", s[k]));
        }
        csv.push('\n');
    }
    std::fs::create_dir_all("out")?;
    std::fs::write("out/constant_chamber_test_rig.csv", csv)?;
    let mut curves = vec![Series::new("analytic (rigid, no air)", &time, &exact)];
    for ((label, _), s) in runs.iter().zip(&series) {
        curves.push(Series::new(label, &time, s));
    }
    plot(
        Path::new("out/constant_chamber_test_rig.png"),
        &[Panel {
            title: "Constant Volume Chamber Test Rig: chamber pressure",
            x_label: "time [s]",
            y_label: "pressure [MPa]",
            series: curves,
        }],
    )?;
    let last = time.len() - 1;
    println!("Constant Volume Chamber Test Rig: 0 -> 5 MPa step at t = {T_STEP} s");
    println!(
        "  analytic (rigid, no air): p(0.5 s) = {:.4} MPa",
        exact[last]
    );
    for ((label, r), s) in runs.iter().zip(&series) {
        println!(
            "  {label:<22} p(0.5 s) = {:.4} MPa  ({} steps)",
            s[last], r.stats.steps
        );
    }
    println!("wrote out/constant_chamber_test_rig.csv and out/constant_chamber_test_rig.png");
    Ok(())
}
