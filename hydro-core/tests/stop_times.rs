//! Steps up to a stop time, where a source's value jumps.

use hydro_core::dae::{DaeSystem, Ida, Options, ResidualError};

/// y0' = u(t) with u a unit step at t = 1 s (u(1) = 1, the value after
/// the edge, as a pulse's or a step source's): y0 = 0 up to the edge;
/// beside it a 100 Hz oscillator (y1' = y2, y2' = −ω²·y1), which keeps
/// the steps short against t, so that t + (1 − t)·(1 − 4U) rounds onto the edge.
struct StepInput;

const EDGE: f64 = 1.0;
const OMEGA: f64 = 2.0 * std::f64::consts::PI * 100.0;

impl DaeSystem for StepInput {
    fn len(&self) -> usize {
        3
    }
    fn residual(
        &mut self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        r: &mut [f64],
    ) -> Result<(), ResidualError> {
        r[0] = yp[0] - if t < EDGE { 0.0 } else { 1.0 };
        r[1] = yp[1] - y[2];
        r[2] = yp[2] + OMEGA * OMEGA * y[1];
        Ok(())
    }
    fn pattern(&self) -> Vec<(usize, usize)> {
        vec![(0, 0), (1, 1), (1, 2), (2, 1), (2, 2)]
    }
    fn jacobian(&mut self, _t: f64, _y: &[f64], _yp: &[f64], cj: f64, v: &mut [f64]) {
        v[0] = cj;
        v[1] = cj;
        v[2] = -1.0;
        v[3] = OMEGA * OMEGA;
        v[4] = cj;
    }
    fn differential(&self) -> Vec<bool> {
        vec![true; 3]
    }
}

#[test]
fn a_step_up_to_a_stop_time_ends_short_of_it_and_sees_the_value_before() {
    let opts = Options {
        rtol: 1e-6,
        atol: vec![1e-8],
        ..Options::default()
    };
    let (y0, yp0) = ([0.0, 1.0, 0.0], [0.0, 0.0, -OMEGA * OMEGA]);
    let mut ida = Ida::new(StepInput, 0.0, &y0, &yp0, opts).unwrap();
    // the failures up to 10 ms before the edge
    let mut fails_before = 0;
    // up to the edge, as the simulation loop goes (a stop counts as
    // reached within 1e-12 of it)
    while ida.time() < EDGE - 1e-12 {
        ida.step(2.0, Some(EDGE)).unwrap();
        assert!(ida.time() < EDGE, "a step ended on the edge");
        if ida.time() < 0.99 * EDGE {
            fails_before = ida.stats.error_test_fails;
        }
    }
    // ending on the edge, a step saw u = 1 and failed its error test (three
    // times here), until one short enough passed with y0 = h·u ≈ 1e-8
    let fails = ida.stats.error_test_fails - fails_before;
    assert_eq!(fails, 0, "error-test failures in the last 10 ms");
    let (mut y, mut yp) = ([0.0; 3], [0.0; 3]);
    ida.solution_at(EDGE, &mut y, &mut yp);
    // exactly: every step before the edge integrates u = 0
    assert_eq!(y[0], 0.0);
}
