//! The 2-way valve loop: the cylinder is at rest when the cap pressure is
//! half the supply (p_A·A_A = p_s·A_B with A_A = 2·A_B), where the valve at
//! its 0.42 mm initial opening drains what the equal feed orifice passes, so
//! the circuit starts close to neutral and settles on its reference.

mod common;
#[allow(dead_code)]
#[path = "../examples/closed_loop_circuit_2_way_valve.rs"]
mod demo;

use common::at;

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
    for (t, reference) in [(0.19, 0.0), (1.4, demo::STEP)] {
        let xt = at(&r, "position.P", t);
        assert!((xt - reference).abs() < 1e-4, "t {t}: {xt}");
        let pa = at(&r, "cylinder.A.p", t);
        assert!(
            (pa / (demo::SUPPLY / 2.0) - 1.0).abs() < 5e-3,
            "t {t}: {pa}"
        );
        let (q_valve, q_feed) = (at(&r, "valve.orifice.q", t), at(&r, "feed.q", t));
        assert!(
            (q_valve / q_feed - 1.0).abs() < 1e-2,
            "t {t}: {q_valve} vs {q_feed}"
        );
    }
}
