//! End-to-end benchmarks of every demo circuit: build, initialise and
//! simulate over the demo's stop time (no file output). Run with `cargo
//! bench -p hydro --bench demos`; divide the stop time by the median for
//! "times faster than real time" (README, "Speed"). The demos and their
//! stop times are `examples/demo_speed.rs`'s list, whose example prints the
//! same runs with their counters (`cargo run --release --example demo_speed`).

#[allow(dead_code)]
#[path = "../examples/demo_speed.rs"]
mod demo_speed;

use criterion::{Criterion, criterion_group, criterion_main};

fn demos(c: &mut Criterion) {
    let mut g = c.benchmark_group("demos");
    g.sample_size(10);
    for (name, t1, run) in demo_speed::DEMOS {
        g.bench_function(format!("{name} ({t1} s)"), |b| {
            b.iter(|| run().expect("runs"))
        });
    }
    g.finish();
}

criterion_group!(benches, demos);
criterion_main!(benches);
