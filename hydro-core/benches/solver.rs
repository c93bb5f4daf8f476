//! Solver benchmarks on the shared test models: ROBER (dense, 3 unknowns)
//! and the 2D heat equation at 10×10 (dense) and 100×100 (sparse LU,
//! 10,000 unknowns), and the linear solvers alone on circuit-like
//! matrices (a chain with local cross-links) from 3 to 96 unknowns, one
//! factorisation (a refactorisation, for the sparse LU) and one solve.
//! Run with `cargo bench -p hydro-core`.

use criterion::{Criterion, criterion_group, criterion_main};
use hydro_core::dae::linalg::{self, Choice};
use hydro_core::dae::{Ida, InitMode, Options};
use hydro_core::test_models::{Heat2d, Roberts};

fn roberts() {
    let (y0, yp0) = Roberts::initial();
    let opts = Options {
        rtol: 1e-4,
        atol: vec![1e-8, 1e-6, 1e-6],
        linear_solver: Choice::Dense,
        ..Options::default()
    };
    let mut ida = Ida::new(Roberts, 0.0, &y0, &yp0, opts).expect("valid problem");
    while ida.time() < 4e10 {
        ida.step(4e10, None).expect("ROBER integrates");
    }
}

fn heat(m: usize, choice: Choice, t1: f64) {
    let model = Heat2d { m };
    let (u0, up0) = model.initial();
    let opts = Options {
        rtol: 0.0,
        atol: vec![1e-3],
        linear_solver: choice,
        // as the SUNDIALS example: u >= 0, IDA's own consistency test
        constraints: Some(vec![1.0; m * m]),
        constraint_tol: f64::INFINITY,
        ..Options::default()
    };
    let mut ida = Ida::new(model, 0.0, &u0, &up0, opts).expect("valid problem");
    ida.calc_ic(InitMode::Derivatives, 0.01)
        .expect("consistent start");
    while ida.time() < t1 {
        ida.step(t1, None).expect("heat2d integrates");
    }
}

/// A circuit-like n×n pattern and values: a tridiagonal chain (node
/// balances and branch laws along a line) with a cross-link every fifth
/// unknown to its neighbour three away, diagonally dominant.
fn circuit_matrix(n: usize) -> (Vec<(usize, usize)>, Vec<f64>) {
    let mut pattern = Vec::new();
    for i in 0..n {
        pattern.push((i, i));
        if i + 1 < n {
            pattern.push((i, i + 1));
            pattern.push((i + 1, i));
        }
        if i % 5 == 0 && i + 3 < n {
            pattern.push((i, i + 3));
            pattern.push((i + 3, i));
        }
    }
    let values = pattern
        .iter()
        .map(|&(r, c)| if r == c { 4.0 } else { -0.7 - 0.01 * r as f64 })
        .collect();
    (pattern, values)
}

/// One factorisation and one solve, as a Newton setup does.
fn factor_and_solve(solver: &mut dyn linalg::LinearSolver, values: &[f64], b: &mut [f64]) {
    solver.factor(values).expect("regular");
    b.iter_mut().for_each(|v| *v = 1.0);
    solver.solve(b).expect("finite");
}

fn linear_solvers(c: &mut Criterion) {
    let mut g = c.benchmark_group("linalg");
    for n in [3, 4, 6, 8, 16, 24, 32, 48, 64, 96] {
        let (pattern, values) = circuit_matrix(n);
        let mut b = vec![0.0; n];
        for (name, choice) in [("dense", Choice::Dense), ("sparse", Choice::Sparse)] {
            let mut solver = linalg::build(choice, n, &pattern).expect("analysed");
            g.bench_function(format!("{name} n={n}"), |bench| {
                bench.iter(|| factor_and_solve(solver.as_mut(), &values, &mut b))
            });
        }
    }
    g.finish();
}

fn benches(c: &mut Criterion) {
    c.bench_function("roberts_dns to 4e10", |b| b.iter(roberts));
    c.bench_function("heat2d 10x10 dense to 10.24", |b| {
        b.iter(|| heat(10, Choice::Dense, 10.24))
    });
    c.bench_function("heat2d 10x10 sparse to 10.24", |b| {
        b.iter(|| heat(10, Choice::Sparse, 10.24))
    });
    let mut slow = c.benchmark_group("large");
    slow.sample_size(10);
    slow.bench_function("heat2d 100x100 sparse to 0.16", |b| {
        b.iter(|| heat(100, Choice::Sparse, 0.16))
    });
    slow.finish();
}

criterion_group!(solver, benches, linear_solvers);
criterion_main!(solver);
