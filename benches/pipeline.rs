//! The switching-at-scale benchmark: a Segmented Pipeline of N segments
//! from rest between a 0 -> 2 MPa sine source and an orifice to tank, over
//! 0.1 s (`examples/long_pipeline.rs`), outputs every 0.1 ms. Run with
//! `cargo bench -p hydro --bench pipeline`; the counters of each size are
//! printed by `cargo run --release --example long_pipeline -- N`.

#[allow(dead_code)]
#[path = "../examples/long_pipeline.rs"]
mod long_pipeline;

use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};
use hydro::core::network::simulate_observed;
use long_pipeline::Start;

fn pipeline(c: &mut Criterion) {
    let mut g = c.benchmark_group("long_pipeline");
    g.sample_size(10);
    for n in [10, 50, 100, 200] {
        g.bench_function(format!("N={n}"), |b| {
            b.iter(|| long_pipeline::run(n, 0.1, Some(1e-4)).expect("runs"))
        });
    }
    // the first 5 ms of a 1000-segment line from rest: most of it
    // unexcited (the case subnormal values made 4x dearer a step)
    g.bench_function("N=1000 first 5 ms", |b| {
        b.iter(|| long_pipeline::run(1000, 0.005, Some(1e-4)).expect("runs"))
    });
    g.finish();
}

/// The time a step of a 1000-segment line takes over its first 20 ms,
/// from rest and from its steady state, the start (initialisation)
/// excluded: criterion's figure is the time per step.
fn per_step(c: &mut Criterion) {
    let mut g = c.benchmark_group("long_pipeline_per_step");
    g.sample_size(10);
    for (name, start) in [("rest", Start::Rest), ("steady", Start::Steady)] {
        g.bench_function(format!("N=1000 20 ms from {name}"), |b| {
            b.iter_custom(|iters| {
                (0..iters)
                    .map(|_| stepping_time_per_step(1000, start, 0.02))
                    .sum()
            })
        });
    }
    g.finish();
}

/// One run's time from its first step to its end, divided by its steps.
fn stepping_time_per_step(n: i64, start: Start, t1: f64) -> Duration {
    let net = long_pipeline::circuit_from(n, start)
        .build()
        .expect("builds");
    let mut first: Option<Instant> = None;
    let r = simulate_observed(net, &long_pipeline::options(t1, Some(1e-4)), &mut |_| {
        first.get_or_insert_with(Instant::now);
    })
    .expect("runs");
    let elapsed = first.map_or(Duration::ZERO, |f| f.elapsed());
    elapsed / r.stats.steps.max(1) as u32
}

/// A 4000-segment line (24,008 unknowns) built, started over 1 µs and
/// written whole as CSV: the work around a run, which grew as N² until
/// 2026-12-22 (name searches, the matching's marks, duplicate names).
fn start_at_scale(c: &mut Criterion) {
    let mut g = c.benchmark_group("long_pipeline_start");
    g.sample_size(10);
    g.bench_function("N=4000 build, start and CSV", |b| {
        b.iter(|| {
            let r = long_pipeline::run(4000, 1e-6, None).expect("runs");
            let names: Vec<&str> = r.names().iter().map(String::as_str).collect();
            r.to_csv(&names).expect("writes").len()
        })
    });
    g.finish();
}

criterion_group!(benches, pipeline, per_step, start_at_scale);
criterion_main!(benches);
