//! The switching-at-scale benchmark: a Segmented Pipeline of N segments
//! from rest between a 0 -> 2 MPa sine source and an orifice to tank, over
//! 0.1 s (`examples/long_pipeline.rs`), outputs every 0.1 ms. Run with
//! `cargo bench -p hydro --bench pipeline`; the counters of each size are
//! printed by `cargo run --release --example long_pipeline -- N`.

#[allow(dead_code)]
#[path = "../examples/long_pipeline.rs"]
mod long_pipeline;

use criterion::{Criterion, criterion_group, criterion_main};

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

criterion_group!(benches, pipeline);
criterion_main!(benches);
