//! Valves against their area laws evaluated by hand (after the errata),
//! through the residual at a state that satisfies them.

use hydro::core::component::{Block, Eval};
use hydro::core::fluid::FluidProps;
use hydro::prelude::*;

/// Flow the block's equation gives at slot values `y` (its `q` slot set to 0), in `modes`.
fn flow(b: &mut dyn Block, y: &mut [f64], q_slot: usize, modes: &[bool]) -> f64 {
    b.prepare().unwrap();
    y[q_slot] = 0.0;
    let fluid = FluidProps::default();
    let yp = vec![0.0; y.len()];
    let e = Eval {
        t: 0.0,
        y,
        yp: &yp,
        modes,
        discrete: &[],
        fluid: &fluid,
    };
    let mut r = vec![0.0; b.info().variables.len()];
    b.residual(&e, &mut r);
    -r[0] // r0 = q − law(…), with q = 0
}

fn turbulent(area: f64, p: f64) -> f64 {
    turbulent_cd(0.7, area, p)
}

fn turbulent_cd(cd: f64, area: f64, p: f64) -> f64 {
    cd * area * (2.0 / 850.0 * p).sqrt()
}

#[test]
fn check_and_relief_valves_open_linearly_between_thresholds() {
    // check valve: slots A.p, B.p, q; modes [p ≤ p_crack, p ≥ p_max, turbulent]
    let p = 7.5e4; // halfway between 3e4 and 1.2e5
    let area = 1e-12 + (1e-4 - 1e-12) * 0.5;
    let q = flow(
        &mut CheckValve::default(),
        &mut [p, 0.0, 0.0],
        2,
        &[false, false, true],
    );
    assert!((q / turbulent(area, p) - 1.0).abs() < 1e-12);
    // relief valve halfway through its regulation range (5e6 .. 5.5e6)
    let p = 5.25e6;
    let area = 1e-12 + (1e-4 - 1e-12) * 0.5;
    let q = flow(
        &mut PressureReliefValve::default(),
        &mut [p, 0.0, 0.0],
        2,
        &[false, false, true],
    );
    assert!((q / turbulent(area, p) - 1.0).abs() < 1e-12);
}

#[test]
fn pilot_pressure_opens_the_pilot_operated_check_valve() {
    // slots A.p, B.p, X.p, q: p_A − p_B = 0.01e5 alone stays closed; pilot 1.5e4 × 5 → p_e = 7.6e4
    let (pa, px) = (1e3, 1.5e4);
    let pe = pa + 5.0 * px;
    let area = 1e-12 + (1e-4 - 1e-12) * (pe - 3e4) / (1.2e5 - 3e4);
    let q = flow(
        &mut PilotOperatedCheckValve::default(),
        &mut [pa, 0.0, px, 0.0],
        3,
        &[false, false, true],
    );
    assert!((q / turbulent(area, pa) - 1.0).abs() < 1e-12);
}

#[test]
fn ball_needle_and_poppet_reach_full_area_at_their_h_max() {
    // (block, h_max from the errata, full area, q slot); slots A.p, B.p, S, q
    let cases: Vec<(Box<dyn Block>, f64, f64)> = vec![
        (
            Box::new(BallValve::default()),
            1.566e-3,
            std::f64::consts::PI * 0.005f64.powi(2) / 4.0,
        ),
        (
            Box::new(NeedleValve::default()),
            2.294e-3,
            std::f64::consts::PI * 0.005f64.powi(2) / 4.0,
        ),
        (
            Box::new(PoppetValve::default()),
            2.595e-3,
            std::f64::consts::PI * 0.01f64.powi(2) / 4.0,
        ),
    ];
    let p = 1e6;
    for (mut b, h_max, a_max) in cases {
        let name = b.info().name;
        // modes: [h ≤ 0, h < h_max, turbulent]
        let at = |b: &mut Box<dyn Block>, h: f64| {
            flow(b.as_mut(), &mut [p, 0.0, h, 0.0], 3, &[false, true, true])
        };
        let just_below = at(&mut b, h_max * (1.0 - 1e-4));
        let full = turbulent_cd(0.65, a_max + 1e-12, p);
        assert!(
            (just_below / full - 1.0).abs() < 2e-3,
            "{name}: middle branch at h_max {just_below} vs {full}"
        );
        let open = flow(
            b.as_mut(),
            &mut [p, 0.0, 1.0, 0.0],
            3,
            &[false, false, true],
        );
        assert!((open / full - 1.0).abs() < 1e-12, "{name} fully open");
        let closed = flow(
            b.as_mut(),
            &mut [p, 0.0, -1e-3, 0.0],
            3,
            &[true, true, true],
        );
        assert!(
            (closed / turbulent_cd(0.65, 1e-12, p) - 1.0).abs() < 1e-12,
            "{name} closed"
        );
    }
}

#[test]
fn shuttle_valve_connects_the_higher_inlet() {
    // slots A.p, A1.p, B.p, q_ab, q_a1b; p_c = p_A − p_A1 = 2e4 ≥ p_cr + p_op = 0: A–B open, A1–B leak
    let mut b = ShuttleValve::default();
    b.prepare().unwrap();
    let fluid = FluidProps::default();
    let y = [1e6, 9.8e5, 0.0, 0.0, 0.0];
    let yp = [0.0; 5];
    // modes: the ramps' thresholds on p_c (shared by both areas), regime AB, regime A1B
    let modes = [false, true, true, true];
    let e = Eval {
        t: 0.0,
        y: &y,
        yp: &yp,
        modes: &modes,
        discrete: &[],
        fluid: &fluid,
    };
    let mut r = [0.0; 2];
    b.residual(&e, &mut r);
    assert!((-r[0] / turbulent(1e-4, 1e6) - 1.0).abs() < 1e-12);
    assert!((-r[1] / turbulent(1e-12, 9.8e5) - 1.0).abs() < 1e-12);
}
