//! End-to-end benchmarks of demo circuits: build, initialise and simulate
//! (no file output). Run with `cargo bench -p hydro --bench demos`.

#[allow(dead_code)]
#[path = "../examples/closed_loop_actuator.rs"]
mod closed_loop;
#[allow(dead_code)]
#[path = "../examples/constant_chamber_test_rig.rs"]
mod constant_chamber;
#[allow(dead_code)]
#[path = "../examples/power_unit_fixed_displacement_pump.rs"]
mod power_unit;

use criterion::{Criterion, criterion_group, criterion_main};

fn demos(c: &mut Criterion) {
    let mut g = c.benchmark_group("demos");
    g.sample_size(10);
    g.bench_function("constant_chamber_test_rig (compliant wall, air)", |b| {
        b.iter(|| constant_chamber::run(true, 0.005).expect("runs"))
    });
    g.bench_function("power_unit_fixed_displacement_pump (5 s)", |b| {
        b.iter(|| power_unit::run(5.0).expect("runs"))
    });
    g.bench_function("closed_loop_actuator (2 s)", |b| {
        b.iter(|| closed_loop::run(2.0).expect("runs"))
    });
    g.finish();
}

criterion_group!(benches, demos);
criterion_main!(benches);
