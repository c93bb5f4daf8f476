//! The solver against SUNDIALS IDA's published anchors (project notes, §3).
#![allow(clippy::excessive_precision)] // published reference values, kept as printed

use hydro_core::dae::{Ida, InitMode, Options, StepOutcome, linalg::Choice};
use hydro_core::test_models::{Heat2d, Roberts};

#[test]
fn roberts_matches_ida_anchor() {
    let (y0, yp0) = Roberts::initial();
    // IDA's idaRoberts_dns, with its dense linear solver (the sparse LU's
    // other rounding moves the second root by 3e-8 of its time)
    let opts = Options {
        rtol: 1e-4,
        atol: vec![1e-8, 1e-6, 1e-6],
        linear_solver: Choice::Dense,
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

/// One output of the idaHeat2D_bnd run: max |u|, and the cumulative
/// counters as the example prints them (order used, nst, nni, nje, last h).
#[derive(Debug)]
struct HeatOut {
    umax: f64,
    k: usize,
    nst: usize,
    nni: usize,
    nje: usize,
    h: f64,
}

/// The idaHeat2D_bnd run, set up as the example: rtol 0, atol 1e-3, u ≥ 0
/// constraints (unless `free`), IDA's own consistency test only (the
/// Constraint Residual Tolerance off), outputs at t = 0.01·2^k (k = 0..10);
/// also the smallest u at those outputs.
fn heat_run(m: usize, choice: Choice, free: bool) -> (Vec<HeatOut>, f64) {
    let model = Heat2d { m };
    let (u0, up0) = model.initial();
    let opts = Options {
        rtol: 0.0,
        atol: vec![1e-3],
        linear_solver: choice,
        constraints: (!free).then(|| vec![1.0; m * m]),
        constraint_tol: f64::INFINITY,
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
        lowest = u.iter().cloned().fold(lowest, f64::min);
        out.push(HeatOut {
            umax: u.iter().cloned().fold(0.0, |a: f64, b| a.max(b.abs())),
            k: ida.last_order(),
            nst: ida.stats.steps,
            nni: ida.stats.newton_iters,
            nje: ida.stats.jacobian_evals,
            h: ida.last_step(),
        });
        tout *= 2.0;
    }
    (out, lowest)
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
fn heat2d_reproduces_idas_published_run() {
    // idaHeat2D_bnd.out (IDA 6.4.1): t, umax, k, nst, nni, nje, h
    let published = [
        (0.01, 8.24602e-01, 2, 13, 20, 9, 2.56e-03),
        (0.02, 6.88908e-01, 2, 15, 23, 10, 5.12e-03),
        (0.04, 4.71178e-01, 3, 19, 28, 10, 5.12e-03),
        (0.08, 2.16305e-01, 3, 23, 33, 10, 1.02e-02),
        (0.16, 4.53754e-02, 4, 29, 41, 11, 2.05e-02),
        (0.32, 1.78933e-03, 4, 36, 50, 12, 4.10e-02),
        (0.64, 1.27055e-20, 1, 41, 59, 14, 1.64e-01),
        (1.28, 1.33143e-33, 1, 43, 61, 16, 6.55e-01),
        (2.56, 5.06358e-37, 1, 44, 62, 17, 1.31e+00),
        (5.12, 4.59087e-39, 1, 45, 63, 18, 2.62e+00),
        (10.24, 5.55366e-41, 1, 46, 64, 19, 5.24e+00),
    ];
    for choice in [Choice::Dense, Choice::Sparse] {
        let (out, _) = heat_run(10, choice, false);
        for (o, &(t, umax, k, nst, nni, nje, h)) in out.iter().zip(&published) {
            // the column to 3 significant digits (it agrees to 6 down to
            // t = 0.64; below 1e-30 the values are round-off of zero)
            if umax > 1e-30 {
                assert!((o.umax / umax - 1.0).abs() < 5e-4, "t {t}: {o:?} vs {umax}");
            } else {
                assert!(o.umax < 1e-30, "t {t}: {o:?}");
            }
            assert_eq!(
                (o.k, o.nst, o.nni, o.nje),
                (k, nst, nni, nje),
                "t {t}: {o:?}"
            );
            assert!((o.h / h - 1.0).abs() < 5e-3, "t {t}: {o:?} vs h {h}");
        }
    }
}

#[test]
fn heat2d_follows_exact_semidiscrete_solution() {
    // atol = 1e-3: the global error stays within a few atol
    let (out, _) = heat_run(10, Choice::Dense, false);
    let mut t = 0.01;
    for o in &out {
        let exact = heat_exact_umax(10, t);
        assert!(
            (o.umax - exact).abs() < 3e-3,
            "t {t}: {o:?} vs exact {exact}"
        );
        t *= 2.0;
    }
}

#[test]
fn heat2d_constraints_keep_the_solution_non_negative() {
    // without u ≥ 0 the decayed solution undershoots; with it (IDA's
    // projection of small violations) the steps stay at or above zero
    let (_, free_low) = heat_run(10, Choice::Dense, true);
    assert!(free_low < -1e-7, "unconstrained minimum {free_low}");
    let (_, low) = heat_run(10, Choice::Dense, false);
    assert!(low > -1e-15, "constrained minimum {low}");
}

#[test]
fn heat2d_large_grid_runs_sparse() {
    // 100x100 = 10,000 unknowns through the sparse LU. At t = 0.08 only the
    // first sine mode of 16x(1-x)y(1-y) is left above 1e-4: umax = b1² e^(-λ t),
    // b1 = 32/π³ (sine coefficient of 4x(1-x)), λ the grid's first eigenvalue.
    let (out, _) = heat_run(100, Choice::Auto, false);
    let dx = 1.0 / 99.0;
    let pi = std::f64::consts::PI;
    let lam = 2.0 * (2.0 - 2.0 * (pi * dx).cos()) / (dx * dx);
    let b1 = 32.0 / pi.powi(3);
    let exact = b1 * b1 * (-lam * 0.08).exp();
    assert!(
        (out[3].umax - exact).abs() < 3e-3,
        "{:?} vs {exact}",
        out[3]
    );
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
