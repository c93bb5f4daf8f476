//! The first step's size, IDA's rule against the searched one, on a system
//! with a closed-form solution.

use hydro_core::dae::{DaeSystem, FirstStep, Ida, Options, ResidualError, StepOutcome};

/// RATE fast ramp y0 = RATE·t beside y1' = −y1 (y1 = e^−t): y0' is huge
/// against its tolerance, though backward Euler follows the ramp exactly.
struct RampAndDecay;

const RATE: f64 = 1e6;

impl DaeSystem for RampAndDecay {
    fn len(&self) -> usize {
        2
    }
    fn residual(
        &mut self,
        _t: f64,
        y: &[f64],
        yp: &[f64],
        r: &mut [f64],
    ) -> Result<(), ResidualError> {
        r[0] = yp[0] - RATE;
        r[1] = yp[1] + y[1];
        Ok(())
    }
    fn pattern(&self) -> Vec<(usize, usize)> {
        vec![(0, 0), (1, 1)]
    }
    fn jacobian(&mut self, _t: f64, _y: &[f64], _yp: &[f64], cj: f64, v: &mut [f64]) {
        v[0] = cj;
        v[1] = 1.0 + cj;
    }
    fn differential(&self) -> Vec<bool> {
        vec![true, true]
    }
}

const RTOL: f64 = 1e-6;
const ATOL: f64 = 1e-8;

fn solver(first_step: FirstStep) -> Ida<RampAndDecay> {
    let opts = Options {
        rtol: RTOL,
        atol: vec![ATOL],
        first_step,
        ..Options::default()
    };
    Ida::new(RampAndDecay, 0.0, &[0.0, 1.0], &[RATE, -1.0], opts).unwrap()
}

/// The end of the first step towards t = 1 s, and the run's steps to 1 s
/// with its solution there.
fn run(first_step: FirstStep) -> (f64, usize, [f64; 2]) {
    let mut ida = solver(first_step);
    let Ok(StepOutcome::Step(t_first)) = ida.step(1.0, Some(1.0)) else {
        panic!("the first step failed")
    };
    while ida.time() < 1.0 {
        ida.step(1.0, Some(1.0)).unwrap();
    }
    let (mut y, mut yp) = ([0.0; 2], [0.0; 2]);
    ida.solution_at(1.0, &mut y, &mut yp);
    (t_first, ida.stats.steps, y)
}

#[test]
fn the_searched_first_step_is_sized_by_the_second_derivative() {
    let (ida_first, ida_steps, ida_y) = run(FirstStep::Ida);
    let (first, steps, y) = run(FirstStep::Searched);
    // IDA's rule: 0.5/‖y'‖ with y0' = 1e6 against a weight of 1e8
    let ida_h0 = 0.5 / (RATE / ATOL / 2f64.sqrt());
    assert!((ida_first / ida_h0 - 1.0).abs() < 1e-9, "{ida_first:e}");
    // backward Euler's error on y1 is h²/2·y1'' (y1'' = 1), weighted by
    // 1/(RTOL + ATOL) in an RMS over two unknowns; the search aims at a
    // quarter of the bound: h = (0.25·2·√2·(RTOL + ATOL))^(1/2) ≈ 8.4e-4 s
    let aimed = (0.5 * 2f64.sqrt() * (RTOL + ATOL)).sqrt();
    assert!(first > 0.3 * aimed && first < 3.0 * aimed, "{first:e}");
    assert!(steps < ida_steps, "{steps} steps, IDA's rule {ida_steps}");
    // both are right to the tolerance: the ramp exactly, the decay to rtol
    for y in [y, ida_y] {
        assert!((y[0] / RATE - 1.0).abs() < 1e-12, "{}", y[0]);
        assert!((y[1] / (-1f64).exp() - 1.0).abs() < 20.0 * RTOL, "{}", y[1]);
    }
}

#[test]
fn the_search_stops_at_the_stop_time() {
    let mut ida = solver(FirstStep::Searched);
    let stop = 1e-6;
    let Ok(StepOutcome::Step(t)) = ida.step(1.0, Some(stop)) else {
        panic!("the first step failed")
    };
    assert!(t <= stop && t > 0.999 * stop, "{t:e}");
}
