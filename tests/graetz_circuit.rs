//! The Graetz circuit demo: the bridge rectifies the flow through the flow
//! control valve, whose pressure compensation holds the flow where the
//! manual's equations put it, evaluated by hand.

mod common;
#[allow(dead_code)]
#[path = "../examples/graetz_circuit.rs"]
mod demo;

use common::{at, run_model};

use hydro::prelude::*;

/// The demo's circuit file run with `settings` applied (`hydro run
/// --set`'s); a run that stops fails the test, naming the settings.
fn run_demo(settings: &[&str]) -> hydro::core::results::Results {
    let text = std::fs::read_to_string("models/graetz_circuit.toml").unwrap();
    run_model(&text, settings, &format!("{settings:?}"))
}

/// The demo's control orifice's flow at a drop `dp` in a fluid of density
/// `rho` and opening `h`, by hand: the Variable Orifice's turbulent law,
/// C_D·A·√(2Δp/ρ), with A = A_leak + A_max/h_max·h.
fn control_orifice_flow(dp: f64, rho: f64, h: f64) -> f64 {
    let area = 1e-12 + 5e-5 / 5e-4 * h;
    0.7 * area * (2.0 * dp / rho).sqrt()
}

/// The valve's flow in the middle of the second, third and fourth
/// half-cycles is the first's to `tol` (relative); `case` names the run.
fn half_cycles_alike(r: &hydro::core::results::Results, tol: f64, case: &str) {
    let first = at(r, "valve.orifice.q", 0.5);
    for t in [1.5, 2.5, 3.5] {
        let later = at(r, "valve.orifice.q", t);
        assert!(
            (later / first - 1.0).abs() < tol,
            "{case} at t = {t}: {later} vs {first}"
        );
    }
}

/// The demo's valve compensates in the first half-cycle, its flow in the
/// band the control orifice's law gives by hand for drops from Δp_set
/// (600 kPa) to `dp_hi`, and alike to 1e-5 in the three half-cycles after.
fn compensated_alike(r: &hydro::core::results::Results, dp_hi: f64) {
    let rho = HydraulicFluid::default().properties().unwrap().rho;
    let q = |dp: f64| control_orifice_flow(dp, rho, demo::OPENING);
    let first = at(r, "valve.orifice.q", 0.5);
    assert!(first > q(6e5) && first < q(dp_hi), "{first}");
    half_cycles_alike(r, 1e-5, "");
}

#[test]
fn bridge_rectifies_and_the_valve_compensates() {
    let r = demo::run(2.0).unwrap();
    let q_valve = r.get("valve.orifice.q").unwrap();
    let q_line = r.get("line.q").unwrap();
    assert!(
        q_valve.iter().all(|q| *q > -1e-9),
        "one direction through the valve"
    );
    assert!(q_line.iter().any(|q| *q > 1e-4) && q_line.iter().any(|q| *q < -1e-4));
    // the source imposes the line pressure (outputs interpolate the steps)
    let p = r.get("line.P.p").unwrap();
    for (k, t) in r.time.iter().enumerate() {
        assert!((demo::line_pressure(*t) - p[k]).abs() < 1e-3 * demo::LINE_AMPLITUDE);
    }
    // the same flow in both half-cycles
    let (fwd, back) = (
        at(&r, "valve.orifice.q", 0.5),
        at(&r, "valve.orifice.q", 1.5),
    );
    assert!((fwd / back - 1.0).abs() < 1e-6, "{fwd} vs {back}");
    // compensated: the control orifice's drop sits in the compensator's
    // band Δp_set … Δp_set + p_reg (0.6 … 0.65 MPa), so by hand
    let rho = HydraulicFluid::default().properties().unwrap().rho;
    let q = |dp: f64| control_orifice_flow(dp, rho, demo::OPENING);
    assert!(
        fwd > q(6e5) && fwd < q(6.5e5),
        "{} < {fwd} < {}",
        q(6e5),
        q(6.5e5)
    );
    // and nearly independent of the line pressure: 4.05 MPa against 5 MPa
    // would change an uncompensated orifice's flow by 11 %
    let lower = at(&r, "valve.orifice.q", 0.3);
    assert!((lower / fwd - 1.0).abs() < 0.01, "{lower} vs {fwd}");
}

#[test]
fn every_predefined_fluid_is_rectified_and_compensated() {
    // each of the 18 fluids in the demo's circuit: a change that repeated
    // a failed start's last plain attempt from the start's modes, instead
    // of those the semi-smooth pass left, changed what the restarts that
    // fall back on it go on from, and the run with Diesel fuel stopped at
    // 2.0038 s, where the check valves crack together
    for fluid in hydro::core::fluid::STOCK_FLUIDS {
        let r = run_demo(&[&format!("fluid.fluid={}", fluid.name)]);
        assert_eq!(r.time.last(), Some(&4.0), "{}", fluid.name);
        // every half-cycle compensates as the first (to three times the
        // run's rtol, 1e-4: Oil-30W's differ by 1.06e-4), in the band the
        // manual's equations give with the fluid's density
        let rho = fluid.properties(75.0, 0.005).unwrap().rho;
        let q = |dp: f64| control_orifice_flow(dp, rho, demo::OPENING);
        let first = at(&r, "valve.orifice.q", 0.5);
        assert!(
            first > q(6e5) && first < q(6.5e5),
            "{}: {first}",
            fluid.name
        );
        half_cycles_alike(&r, 3e-4, fluid.name);
    }
}

#[test]
fn a_valve_near_closed_regulates_at_every_tolerance_and_output_step() {
    // openings of 1/250 to 1/50 of the demo's: the Pressure Compensator
    // regulates within a tolerance of its closed end, where its flow moves
    // 1e-7 m³/s per Pa. The modified Newton's rate test accepted states
    // off its equation there (its outlet above the supply with a forward
    // flow) and 18 of these 24 runs stopped near a half-cycle's end; the
    // bridge has no states, so its steps are corrected by full Newton.
    // Every run ends compensated in the band the manual's equations give,
    // in every half-cycle
    for opening in [1e-6, 2.5e-6, 5e-6] {
        for rtol in [1e-3, 1e-4] {
            for output_step in [5e-3, 2e-3, 1e-3, 5e-4] {
                let r = run_demo(&[
                    &format!("opening.value={opening}"),
                    &format!("simulation.rtol={rtol}"),
                    &format!("simulation.output_step={output_step}"),
                ]);
                regulated_to_the_end(&r, opening, &format!("rtol {rtol}, outputs {output_step}"));
            }
        }
    }
}

/// A run of the demo's valve at `opening` reaches 4 s, its flow in the
/// middle of every half-cycle in the band the control orifice's law gives
/// by hand for drops of 600 to 650 kPa (Δp_set, Δp_set + p_reg); `case`
/// names the run.
fn regulated_to_the_end(r: &hydro::core::results::Results, opening: f64, case: &str) {
    let rho = HydraulicFluid::default().properties().unwrap().rho;
    let q = |dp: f64| control_orifice_flow(dp, rho, opening);
    assert_eq!(r.time.last(), Some(&4.0), "opening {opening}, {case}");
    for t in [0.5, 1.5, 2.5, 3.5] {
        let flow = at(r, "valve.orifice.q", t);
        assert!(
            flow > q(6e5) && flow < q(6.5e5),
            "opening {opening}, {case}: {flow} at t = {t}"
        );
    }
}

#[test]
fn a_chamber_at_the_valve_inlet_keeps_the_compensator_on_its_law() {
    // the bridge with a 10 cm³ Constant Volume Chamber at the valve's
    // inlet: a state, so its steps are corrected by the modified Newton.
    // Near a half-cycle's end its matrix, formed where the compensator
    // regulates steeply, took the compensator's equation off by 150 % of
    // its flow for a correction within the tolerance (its outlet above its
    // inlet with a forward flow); the corrected steps' derivative-free
    // equations are now checked. Before, five of these six runs stopped
    // near t = 1 s or 2 s. Every run ends compensated in the band the
    // manual's equations give, in every half-cycle
    let text = std::fs::read_to_string("models/graetz_circuit.toml")
        .unwrap()
        .replace(
            "\"cv_in_line.B\" = [\"valve.A\",",
            "\"cv_in_line.B\" = [\"chamber.A\", \"valve.A\",",
        )
        .replace(
            "[connections]",
            "[blocks.chamber]\nblock = \"Constant Volume Chamber\"\nvolume = 1e-5\n\n[connections]",
        );
    let model = hydro::model::ModelFile::parse("chamber.toml", &text).unwrap();
    assert!(model.block_names().contains(&"chamber"));
    for opening in [1e-6, 2.5e-6, 5e-6] {
        for rtol in [1e-3, 1e-4] {
            let r = run_model(
                &text,
                &[
                    format!("opening.value={opening}"),
                    format!("simulation.rtol={rtol}"),
                ],
                &format!("opening {opening}, rtol {rtol}"),
            );
            regulated_to_the_end(&r, opening, &format!("rtol {rtol}, with the chamber"));
        }
    }
}

#[test]
fn a_cold_start_far_from_rest_is_found_by_continuation() {
    // the line's sine started at 5 rad: −4.79 MPa at t = 0. From zero
    // pressures and flows no Newton of the start converged (the run
    // stopped at t = 0, "could not find consistent initial conditions");
    // the start by continuation raises the sources from rest. The bridge
    // has no states, so its consistent state is the one the demo's run
    // passes through where its sine has that phase, t = 5/π s, which the
    // demo's run ends on (the stop time is an output)
    let phase = 5.0;
    let cold = run_demo(&[&format!("line_pressure.phase={phase}")]);
    let t_same = phase / (2.0 * std::f64::consts::PI * 0.5);
    let tracked = run_demo(&[&format!("simulation.t1={t_same}")]);
    assert!((tracked.time.last().unwrap() - t_same).abs() < 1e-12);
    for name in [
        "line.P.p",
        "line.q",
        "valve.orifice.q",
        "valve.A.p",
        "valve.B.p",
    ] {
        let (start, there) = (
            cold.get(name).unwrap()[0],
            *tracked.get(name).unwrap().last().unwrap(),
        );
        assert!(
            (start - there).abs() <= 1e-4 * there.abs(),
            "{name}: {start} at the cold start, {there} tracked"
        );
    }
    assert_eq!(cold.time.last(), Some(&4.0));
}

#[test]
fn a_steep_compensator_regulates_in_its_narrow_band_without_warnings() {
    // a compensator a hundred times steeper (regulation range 500 Pa): at
    // 0.981 s, where the line pressure falls through zero and the bridge's
    // flows reverse, no step of the modified Newton converged and the run
    // went on only by passing over the point, with a warning. Corrected by
    // full Newton (the bridge has no states), every step converges; the
    // valve compensates in the band Δp_set … Δp_set + p_reg by hand, alike
    // in every half-cycle
    let r = run_demo(&["valve.p_reg=500"]);
    assert_eq!(r.time.last(), Some(&4.0));
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    compensated_alike(&r, 6.005e5);
}

#[test]
fn a_point_no_step_converges_from_is_passed_over() {
    // the tank-side outlet check valve's critical Reynolds number at 0.12
    // (12 in the demo), rtol 1e-3: at 2.996 s, where the line pressure
    // rises through zero and the bridge's flows reverse, no step converges
    // from the settled state and the run would stop there. It goes on from
    // the consistent state 5 ns later (a millionth of the output step),
    // with a warning, and compensates in every half-cycle as in the first,
    // in the band Δp_set … Δp_set + p_reg by hand. That run keeps IDA's
    // order rise, which meets the point; with the circuits' own (a rise
    // after steps of nearly one size) the run meets none, and compensates
    // alike without passing over one
    let settings = ["cv_out_tank.re_cr=0.12", "simulation.rtol=1e-3"];
    let passed_over = |r: &hydro::core::results::Results| {
        r.warnings
            .iter()
            .filter(|w| w.contains("no step converged"))
            .count()
    };
    let r = run_demo(&[settings[0], settings[1], "simulation.order_rise=ida"]);
    assert_eq!(r.time.last(), Some(&4.0));
    let passed = passed_over(&r);
    assert!(passed > 0 && passed <= 3, "{:?}", r.warnings);
    compensated_alike(&r, 6.5e5);
    let r = run_demo(&settings);
    assert_eq!(r.time.last(), Some(&4.0));
    assert_eq!(passed_over(&r), 0, "{:?}", r.warnings);
    compensated_alike(&r, 6.5e5);
}

#[test]
fn a_check_valve_iterate_just_under_its_cracking_pressure_keeps_its_area() {
    // a check valve leaking 1e-14 m² (1e-12 in the demo): an iterate a
    // mode behind it, on the opening line just under the cracking
    // pressure, carried the line past its end to a negative area, whose
    // hydraulic diameter √(4A/π) is not a number, and the run stopped at
    // 0.996 s. The line is held at the law's own end value there: the
    // bridge rectifies and compensates to the end, the valve's flow one
    // way only and alike in every half-cycle
    let r = run_demo(&["cv_in_tank.area_leak=1e-14"]);
    assert_eq!(r.time.last(), Some(&4.0));
    let q = r.get("valve.orifice.q").unwrap();
    assert!(
        q.iter().all(|q| *q > -1e-9),
        "one direction through the valve"
    );
    half_cycles_alike(&r, 1e-5, "");
}
