//! The 2-way valve loop: the cylinder is at rest when the cap pressure is
//! half the supply (p_A·A_A = p_s·A_B with A_A = 2·A_B), where the valve at
//! its 0.42 mm initial opening drains what the equal feed orifice passes, so
//! the circuit starts close to neutral and settles on its reference.

mod common;
#[allow(dead_code)]
#[path = "../examples/closed_loop_circuit_2_way_valve.rs"]
mod demo;

use common::{at, run_model};

#[test]
fn neutral_balance_and_settling() {
    let r = demo::run(1.5).unwrap();
    // the rod line's orifice sits at its critical pressure (0.3 Pa) once the
    // piston settles: its regime must not chatter there (it made 2,726
    // located crossings when restarts re-initialised the continuous
    // switches without freezing them)
    assert!(r.stats.roots < 50, "{} crossings", r.stats.roots);
    let x = r.get("position.P").unwrap();
    let early = x
        .iter()
        .zip(&r.time)
        .filter(|(_, t)| **t < 0.2)
        .fold(0.0f64, |m, (v, _)| m.max(v.abs()));
    assert!(early < 2e-3, "close to neutral from the start: {early}");
    settled_on_references(&r, "the demo");
}

/// At rest before the step and after it: on its reference, the cap at half
/// the supply, the valve draining what the feed passes.
fn settled_on_references(r: &hydro::core::results::Results, case: &str) {
    for (t, reference) in [(0.19, 0.0), (1.4, demo::STEP)] {
        let xt = at(r, "position.P", t);
        assert!((xt - reference).abs() < 1e-4, "{case}, t {t}: {xt}");
        let pa = at(r, "cylinder.A.p", t);
        assert!(
            (pa / (demo::SUPPLY / 2.0) - 1.0).abs() < 5e-3,
            "{case}, t {t}: {pa}"
        );
        let (q_valve, q_feed) = (at(r, "valve.orifice.q", t), at(r, "feed.q", t));
        assert!(
            (q_valve / q_feed - 1.0).abs() < 1e-2,
            "{case}, t {t}: {q_valve} vs {q_feed}"
        );
    }
}

#[test]
fn a_rod_line_with_a_narrow_laminar_band_settles() {
    // the rod line's Re_cr at 1/100 of the default: a laminar band of
    // 0.24 mPa where its √Δp law has no bounded slope, met as the piston
    // settles. The modified Newton sent the iterate across it and back at
    // every h above 4e-9 s: each of these runs stopped at its step limit
    // between t = 0.53 and 0.58 s
    let text = std::fs::read_to_string("models/closed_loop_circuit_2_way_valve.toml")
        .unwrap()
        .replace("record = [", "record = [\"feed.q\", ");
    for rtol in [1e-3, 1e-4, 1e-5, 1e-6] {
        let case = format!("Re_cr 0.12, rtol {rtol}");
        let settings = [
            "rod_line.re_cr=0.12".to_string(),
            format!("simulation.rtol={rtol}"),
        ];
        let r = run_model(&text, &settings, &case);
        assert_eq!(r.time.last(), Some(&1.5), "{case}");
        settled_on_references(&r, &case);
    }
}
