//! Consistent initial conditions against the Constraint Residual Tolerance.

use hydro_core::dae::{DaeSystem, Ida, InitMode, Options, ResidualError};

/// y0' = −y0 with the constraint y1² = 1 + y0: at y0 = 1, y1 = √2, which no
/// double meets exactly (1.4142135623730951² − 2 = 4.4e−16).
struct Root2;

impl DaeSystem for Root2 {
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
        r[0] = yp[0] + y[0];
        r[1] = y[1] * y[1] - 1.0 - y[0];
        Ok(())
    }
    fn pattern(&self) -> Vec<(usize, usize)> {
        vec![(0, 0), (1, 0), (1, 1)]
    }
    fn jacobian(&mut self, _t: f64, y: &[f64], _yp: &[f64], cj: f64, v: &mut [f64]) {
        v[0] = 1.0 + cj;
        v[1] = -1.0;
        v[2] = 2.0 * y[1];
    }
    fn differential(&self) -> Vec<bool> {
        vec![true, false]
    }
}

fn consistent(tol: f64, scaling: bool) -> Result<[f64; 3], String> {
    let opts = Options {
        constraint_tol: tol,
        function_scaling: scaling,
        ..Options::default()
    };
    let mut ida =
        Ida::new(Root2, 0.0, &[1.0, 1.0], &[0.0, 0.0], opts).map_err(|e| e.to_string())?;
    ida.calc_ic(InitMode::Derivatives, 0.1)
        .map_err(|e| e.to_string())?;
    let (mut y, mut yp) = ([0.0; 2], [0.0; 2]);
    ida.solution_at(0.0, &mut y, &mut yp);
    Ok([y[0], y[1], yp[0]])
}

#[test]
fn the_constraint_is_met_to_the_tolerance() {
    for scaling in [false, true] {
        let [y0, y1, yp0] = consistent(1e-12, scaling).unwrap();
        assert_eq!(y0, 1.0, "the differential unknown keeps its start value");
        assert!((y1 - 2f64.sqrt()).abs() <= 4.0 * f64::EPSILON, "{y1}");
        assert!((yp0 + 1.0).abs() <= 1e-12, "{yp0}");
    }
}

#[test]
fn a_tolerance_below_round_off_fails_naming_the_equation() {
    let err = consistent(1e-30, true).unwrap_err();
    assert!(
        err.contains("equation 1") && err.contains("Constraint Residual Tolerance"),
        "{err}"
    );
}

/// y0' = −y0 (with `states`; else y0 = 1) with the constraint |y1| + 1000
/// = 0, which no y1 meets: Newton's steps cross y1 = 0 and the line search
/// brings the norm of the step down towards 1000 ever more slowly.
struct NoSolution {
    states: bool,
}

impl DaeSystem for NoSolution {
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
        r[0] = if self.states {
            yp[0] + y[0]
        } else {
            y[0] - 1.0
        };
        r[1] = y[1].abs() + 1e3;
        Ok(())
    }
    fn pattern(&self) -> Vec<(usize, usize)> {
        vec![(0, 0), (1, 1)]
    }
    fn jacobian(&mut self, _t: f64, y: &[f64], _yp: &[f64], cj: f64, v: &mut [f64]) {
        v[0] = if self.states { 1.0 + cj } else { 1.0 };
        v[1] = if y[1] < 0.0 { -1.0 } else { 1.0 };
    }
    fn differential(&self) -> Vec<bool> {
        vec![self.states, false]
    }
}

/// The Jacobians [`Ida::calc_ic`] forms before it gives up on [`NoSolution`].
fn jacobians_to_give_up(states: bool) -> usize {
    let mut ida = Ida::new(
        NoSolution { states },
        0.0,
        &[1.0, 0.5],
        &[0.0, 0.0],
        Options::default(),
    )
    .unwrap();
    let err = ida.calc_ic(InitMode::Derivatives, 0.1).unwrap_err();
    assert!(err.to_string().contains("equation 1"), "{err}");
    ida.stats.jacobian_evals
}

#[test]
fn an_initialisation_without_a_solution_gives_up_after_a_few_matrices() {
    // a matrix that no longer moves the step's norm is not formed again and
    // again, and a shorter h_ic is not tried after it: three Newton solves
    // (the derivatives, every unknown, the derivatives again) each stop
    // after a few of their twenty matrices (the derivatives at five
    // lengths of h_ic, then every unknown, formed 120 matrices, then 36)
    let jacobians = jacobians_to_give_up(true);
    assert!(jacobians < 20, "{jacobians} Jacobians");
}

#[test]
fn an_initialisation_without_states_solves_once() {
    // h_ic enters only through the states' derivatives: without states
    // the derivatives' solve is over every unknown, and IDA's solve for
    // every unknown after it would repeat it (with it, 12 matrices; with
    // five lengths of h_ic as well, 36)
    let jacobians = jacobians_to_give_up(false);
    assert!(jacobians < 10, "{jacobians} Jacobians");
}

/// The slope of an algebraic unknown after the initialisation: for Root2,
/// y1 = √(1 + y0) with y0' = −y0, so y1' = −y0/(2·√(1 + y0)) = −1/(2√2)
/// at y0 = 1 (differentiated by hand). The slope is found from the
/// residual's change over δ with the state held consistent, so it is exact
/// to the difference's truncation (δ·y1''), whatever the tolerance the
/// constraint is met to.
#[test]
fn the_algebraic_slope_is_the_derivative_of_the_constraint() {
    for (tol, scaling) in [(1e-12, false), (1e-6, false), (1e-3, true)] {
        let opts = Options {
            constraint_tol: tol,
            function_scaling: scaling,
            ..Options::default()
        };
        let mut ida = Ida::new(Root2, 0.0, &[1.0, 1.0], &[0.0, 0.0], opts).unwrap();
        ida.calc_ic(InitMode::Derivatives, 0.1).unwrap();
        let (mut y, mut yp) = ([0.0; 2], [0.0; 2]);
        ida.solution_at(0.0, &mut y, &mut yp);
        let exact = -y[0] / (2.0 * (1.0 + y[0]).sqrt());
        assert!(
            (yp[1] - exact).abs() <= 1e-7 * exact.abs(),
            "tolerance {tol}: y1' = {} against {exact}",
            yp[1]
        );
    }
}
