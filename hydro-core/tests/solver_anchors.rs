//! The solver against SUNDIALS IDA's published anchors (project notes, §3).
#![allow(clippy::excessive_precision)] // published reference values, kept as printed

use hydro_core::dae::{Ida, InitMode, Options, StepOutcome, linalg::Choice};
use hydro_core::test_models::{Heat2d, Roberts};

#[test]
fn roberts_matches_ida_anchor() {
    let (y0, yp0) = Roberts::initial();
    let opts = Options {
        rtol: 1e-4,
        atol: vec![1e-8, 1e-6, 1e-6],
        ..Options::default()
    };
    let mut ida = Ida::new(Roberts, 0.0, &y0, &yp0, opts).unwrap();
    let mut roots = Vec::new();
    let mut tout = 0.4;
    let mut y = [0.0; 3];
    let mut yp = [0.0; 3];
    while tout <= 4.1e10 {
        loop {
            if ida.time() >= tout {
                ida.solution_at(tout, &mut y, &mut yp);
                break;
            }
            match ida.step(tout, None).unwrap() {
                StepOutcome::Root(t, dirs) => roots.push((t, dirs)),
                StepOutcome::Step(_) => {}
            }
        }
        tout *= 10.0;
    }
    let s = ida.stats;
    insta::assert_snapshot!(
        format!("nst {} nre {} nni {} nje {} nnf {} ncfn {} netf {} k {}", s.steps, s.residual_evals,
            s.newton_iters, s.jacobian_evals, s.newton_fails, s.step_newton_fails, s.error_test_fails, ida.last_order()),
        @"nst 362 nre 537 nni 537 nje 60 nnf 5 ncfn 0 netf 15 k 2"
    );
    assert_eq!(roots.len(), 2);
    assert!(
        (roots[0].0 / 0.26401600143062631 - 1.0).abs() < 1e-8,
        "{}",
        roots[0].0
    );
    assert_eq!(roots[0].1, vec![0, 1]);
    assert!(
        (roots[1].0 / 20787968.211733352 - 1.0).abs() < 1e-8,
        "{}",
        roots[1].0
    );
    assert_eq!(roots[1].1, vec![-1, 0]);
    let reference = [
        5.2083474251394888e-08,
        2.0833390772616859e-13,
        9.9999994791631752e-01,
    ];
    let atol = [1e-8, 1e-6, 1e-6];
    for i in 0..3 {
        assert!((y[i] - reference[i]).abs() <= 1e-4 * reference[i].abs() + 10.0 * atol[i]);
    }
    assert!(s.steps as f64 <= 1.1 * 362.0, "steps {}", s.steps);
    assert!(
        s.jacobian_evals as f64 <= 1.1 * 60.0,
        "jacobians {}",
        s.jacobian_evals
    );
}

/// The idaHeat2D_bnd run: umax at t = 0.01·2^k (k = 0..10), the smallest
/// u at those outputs, and the counters; as the example, with u ≥ 0
/// constraints and the boundary out of the error test, unless `free`.
fn heat_run(m: usize, choice: Choice, free: bool) -> (Vec<f64>, f64, hydro_core::dae::Stats) {
    let model = Heat2d { m };
    let (u0, up0) = model.initial();
    let opts = Options {
        rtol: 0.0,
        atol: vec![1e-3],
        linear_solver: choice,
        constraints: (!free).then(|| vec![1.0; m * m]),
        suppress_alg: true,
        ..Options::default()
    };
    let mut ida = Ida::new(model, 0.0, &u0, &up0, opts).unwrap();
    ida.calc_ic(InitMode::Derivatives, 0.01).unwrap();
    let mut out = Vec::new();
    let mut lowest = f64::INFINITY;
    let mut tout = 0.01;
    let mut u = vec![0.0; m * m];
    let mut up = vec![0.0; m * m];
    for _ in 0..11 {
        while ida.time() < tout {
            ida.step(tout, None).unwrap();
        }
        ida.solution_at(tout, &mut u, &mut up);
        out.push(u.iter().cloned().fold(0.0, |a: f64, b| a.max(b.abs())));
        lowest = u.iter().cloned().fold(lowest, f64::min);
        tout *= 2.0;
    }
    (out, lowest, ida.stats)
}

fn heat_umax(m: usize, choice: Choice) -> (Vec<f64>, hydro_core::dae::Stats) {
    let (umax, _, stats) = heat_run(m, choice, false);
    (umax, stats)
}

/// Exact solution of the semi-discrete heat equation by discrete sine expansion.
fn heat_exact_umax(m: usize, t: f64) -> f64 {
    let n = m - 1;
    let dx = 1.0 / n as f64;
    let pi = std::f64::consts::PI;
    let f = |x: f64| 4.0 * x * (1.0 - x);
    let mut c = vec![vec![0.0; n]; n];
    for p in 1..n {
        for q in 1..n {
            let mut s = 0.0;
            for i in 1..n {
                for j in 1..n {
                    let (x, y) = (i as f64 * dx, j as f64 * dx);
                    s += f(x) * f(y) * (p as f64 * pi * x).sin() * (q as f64 * pi * y).sin();
                }
            }
            c[p][q] = s * 4.0 / (n * n) as f64;
        }
    }
    let mut umax: f64 = 0.0;
    for i in 1..n {
        for j in 1..n {
            let (x, y) = (i as f64 * dx, j as f64 * dx);
            let mut u = 0.0;
            for p in 1..n {
                for q in 1..n {
                    let lam =
                        (4.0 - 2.0 * (p as f64 * pi * dx).cos() - 2.0 * (q as f64 * pi * dx).cos())
                            / (dx * dx);
                    u += c[p][q]
                        * (-lam * t).exp()
                        * (p as f64 * pi * x).sin()
                        * (q as f64 * pi * y).sin();
                }
            }
            umax = umax.max(u.abs());
        }
    }
    umax
}

#[test]
fn heat2d_follows_exact_semidiscrete_solution() {
    let published = [
        8.24602e-01,
        6.88908e-01,
        4.71178e-01,
        2.16305e-01,
        4.53754e-02,
        1.78933e-03,
    ];
    for choice in [Choice::Dense, Choice::Sparse] {
        let (umax, stats) = heat_umax(10, choice);
        assert_eq!(stats.error_test_fails, 0);
        let mut t = 0.01;
        for (k, got) in umax.iter().enumerate() {
            let exact = heat_exact_umax(10, t);
            // atol = 1e-3: the global error stays within a few atol
            assert!(
                (got - exact).abs() < 3e-3,
                "t {t}: umax {got} vs exact {exact}"
            );
            if k < published.len() {
                // IDA's own column agrees with ours to its tolerance
                assert!(
                    (got - published[k]).abs() < 1e-3,
                    "t {t}: umax {got} vs IDA {}",
                    published[k]
                );
            }
            t *= 2.0;
        }
    }
}

#[test]
fn heat2d_constraints_keep_the_solution_non_negative() {
    // without u ≥ 0 the decayed solution undershoots by about atol·1e-3;
    // with it (IDA's projection of small violations) the steps stay at or
    // above zero, and once the solution is below the tolerance it collapses
    // to zero as IDA's published column does (1.27e-20 at t = 0.64)
    let (_, free_low, _) = heat_run(10, Choice::Dense, true);
    assert!(free_low < -1e-7, "unconstrained minimum {free_low}");
    let (umax, low, stats) = heat_run(10, Choice::Dense, false);
    assert!(low > -1e-15, "constrained minimum {low}");
    assert!(umax[6..].iter().all(|u| *u < 1e-15), "{:?}", &umax[6..]);
    assert_eq!(stats.step_newton_fails, 0);
}

#[test]
fn heat2d_large_grid_runs_sparse() {
    // 100x100 = 10,000 unknowns through the sparse LU. At t = 0.08 only the
    // first sine mode of 16x(1-x)y(1-y) is left above 1e-4: umax = b1² e^(-λ t),
    // b1 = 32/π³ (sine coefficient of 4x(1-x)), λ the grid's first eigenvalue.
    let (umax, _) = heat_umax(100, Choice::Auto);
    let dx = 1.0 / 99.0;
    let pi = std::f64::consts::PI;
    let lam = 2.0 * (2.0 - 2.0 * (pi * dx).cos()) / (dx * dx);
    let b1 = 32.0 / pi.powi(3);
    let exact = b1 * b1 * (-lam * 0.08).exp();
    assert!((umax[3] - exact).abs() < 3e-3, "{} vs {exact}", umax[3]);
}

#[test]
fn bad_constraints_are_refused_before_the_run() {
    let model = Heat2d { m: 4 };
    let (u0, up0) = model.initial();
    let with = |c: Vec<f64>, u: &[f64]| {
        let opts = Options {
            constraints: Some(c),
            ..Options::default()
        };
        match Ida::new(model.clone(), 0.0, u, &up0, opts) {
            Ok(_) => String::new(),
            Err(e) => e.to_string(),
        }
    };
    assert!(with(vec![1.0; 3], &u0).contains("3 entries for 16"));
    assert!(with(vec![3.0; 16], &u0).contains("code 3"));
    let mut negative = u0.clone();
    negative[5] = -1.0;
    assert!(with(vec![1.0; 16], &negative).contains("unknown 5"));
    assert_eq!(with(vec![1.0; 16], &u0), "");
}
