//! The iteration matrix's age limit (`Options::matrix_age`, CVODE's MSBP).

use hydro_core::dae::{DaeSystem, Ida, Options, ResidualError};

/// y' = −y: linear, so IDA's rule keeps one matrix as long as h changes
/// little.
struct Decay;

impl DaeSystem for Decay {
    fn len(&self) -> usize {
        1
    }
    fn residual(
        &mut self,
        _t: f64,
        y: &[f64],
        yp: &[f64],
        r: &mut [f64],
    ) -> Result<(), ResidualError> {
        r[0] = yp[0] + y[0];
        Ok(())
    }
    fn pattern(&self) -> Vec<(usize, usize)> {
        vec![(0, 0)]
    }
    fn jacobian(&mut self, _t: f64, _y: &[f64], _yp: &[f64], cj: f64, v: &mut [f64]) {
        v[0] = cj + 1.0;
    }
    fn differential(&self) -> Vec<bool> {
        vec![true]
    }
}

/// (steps, Jacobians) of a run to t = 10 with the given age limit, and the
/// most steps one matrix served.
fn run(matrix_age: Option<usize>) -> (usize, usize, usize) {
    let opts = Options {
        matrix_age,
        ..Options::default()
    };
    let mut ida = Ida::new(Decay, 0.0, &[1.0], &[-1.0], opts).unwrap();
    let (mut last, mut longest, mut jacobians) = (0, 0, 0);
    while ida.time() < 10.0 {
        ida.step(10.0, Some(10.0)).unwrap();
        if ida.stats.jacobian_evals != jacobians {
            jacobians = ida.stats.jacobian_evals;
            longest = longest.max(ida.stats.steps - 1 - last);
            last = ida.stats.steps - 1;
        }
    }
    longest = longest.max(ida.stats.steps - last);
    (ida.stats.steps, ida.stats.jacobian_evals, longest)
}

#[test]
fn a_matrix_lives_at_most_its_age_limit() {
    let (_, ida_jacobians, ida_longest) = run(None);
    assert!(
        ida_longest > 5,
        "IDA's rule keeps a matrix {ida_longest} steps"
    );
    let (_, jacobians, longest) = run(Some(5));
    assert!(longest <= 5, "a matrix served {longest} steps");
    assert!(
        jacobians > ida_jacobians,
        "{jacobians} against {ida_jacobians}"
    );
}
