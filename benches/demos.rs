//! End-to-end benchmarks of every demo circuit: build, initialise and
//! simulate over the demo's stop time (no file output). Run with `cargo
//! bench -p hydro --bench demos`; divide the stop time by the median for
//! "times faster than real time" (README, "Speed"). The quick look at the
//! same runs with their counters: `cargo run --release --example demo_speed`.

#[allow(dead_code)]
#[path = "../examples/circuit_3_way_valve_diff_cylinder.rs"]
mod circuit_3_way_valve_diff_cylinder;
#[allow(dead_code)]
#[path = "../examples/circuit_single_acting_cylinder.rs"]
mod circuit_single_acting_cylinder;
#[allow(dead_code)]
#[path = "../examples/closed_loop_actuator.rs"]
mod closed_loop_actuator;
#[allow(dead_code)]
#[path = "../examples/closed_loop_circuit_2_way_valve.rs"]
mod closed_loop_circuit_2_way_valve;
#[allow(dead_code)]
#[path = "../examples/closed_loop_circuit_4_way_valve_cust_cyl.rs"]
mod closed_loop_circuit_4_way_valve_cust_cyl;
#[allow(dead_code)]
#[path = "../examples/constant_chamber_test_rig.rs"]
mod constant_chamber_test_rig;
#[allow(dead_code)]
#[path = "../examples/cylinder_da_flexible_clamping.rs"]
mod cylinder_da_flexible_clamping;
#[allow(dead_code)]
#[path = "../examples/graetz_circuit.rs"]
mod graetz_circuit;
#[allow(dead_code)]
#[path = "../examples/hydraulic_flapper_nozzle_amplifier.rs"]
mod hydraulic_flapper_nozzle_amplifier;
#[allow(dead_code)]
#[path = "../examples/linkage_mechanism.rs"]
mod linkage_mechanism;
#[allow(dead_code)]
#[path = "../examples/power_unit_fixed_displacement_pump.rs"]
mod power_unit_fixed_displacement_pump;
#[allow(dead_code)]
#[path = "../examples/power_unit_pressure_red_valve.rs"]
mod power_unit_pressure_red_valve;
#[allow(dead_code)]
#[path = "../examples/rot_system_stick_slip.rs"]
mod rot_system_stick_slip;
#[allow(dead_code)]
#[path = "../examples/simple_mechanical_system.rs"]
mod simple_mechanical_system;
#[allow(dead_code)]
#[path = "../examples/three_position_valve_actuator.rs"]
mod three_position_valve_actuator;
#[allow(dead_code)]
#[path = "../examples/translational_hardstop.rs"]
mod translational_hardstop;
#[allow(dead_code)]
#[path = "../examples/two_position_valve_actuator.rs"]
mod two_position_valve_actuator;
#[allow(dead_code)]
#[path = "../examples/variable_chamber_test_rig.rs"]
mod variable_chamber_test_rig;

use criterion::{Criterion, criterion_group, criterion_main};

fn demos(c: &mut Criterion) {
    let mut g = c.benchmark_group("demos");
    g.sample_size(10);
    g.bench_function("circuit_3_way_valve_diff_cylinder (3.0 s)", |b| {
        b.iter(|| circuit_3_way_valve_diff_cylinder::run(3.0).expect("runs"))
    });
    g.bench_function("circuit_single_acting_cylinder (5.0 s)", |b| {
        b.iter(|| circuit_single_acting_cylinder::run(5.0).expect("runs"))
    });
    g.bench_function("closed_loop_actuator (2.0 s)", |b| {
        b.iter(|| closed_loop_actuator::run(2.0).expect("runs"))
    });
    g.bench_function("closed_loop_circuit_2_way_valve (1.5 s)", |b| {
        b.iter(|| closed_loop_circuit_2_way_valve::run(1.5).expect("runs"))
    });
    g.bench_function("closed_loop_circuit_4_way_valve_cust_cyl (2.0 s)", |b| {
        b.iter(|| closed_loop_circuit_4_way_valve_cust_cyl::run(2.0).expect("runs"))
    });
    g.bench_function("constant_chamber_test_rig (0.5 s)", |b| {
        b.iter(|| constant_chamber_test_rig::run(true, 0.005).expect("runs"))
    });
    g.bench_function("cylinder_da_flexible_clamping (2.5 s)", |b| {
        b.iter(|| cylinder_da_flexible_clamping::run(2.5).expect("runs"))
    });
    g.bench_function("graetz_circuit (4.0 s)", |b| {
        b.iter(|| graetz_circuit::run(4.0).expect("runs"))
    });
    g.bench_function("hydraulic_flapper_nozzle_amplifier (2.0 s)", |b| {
        b.iter(|| hydraulic_flapper_nozzle_amplifier::run(2.0).expect("runs"))
    });
    g.bench_function("linkage_mechanism (2.0 s)", |b| {
        b.iter(|| linkage_mechanism::run(2.0).expect("runs"))
    });
    g.bench_function("power_unit_fixed_displacement_pump (5.0 s)", |b| {
        b.iter(|| power_unit_fixed_displacement_pump::run(5.0).expect("runs"))
    });
    g.bench_function("power_unit_pressure_red_valve (3.0 s)", |b| {
        b.iter(|| power_unit_pressure_red_valve::run(3.0).expect("runs"))
    });
    g.bench_function("rot_system_stick_slip (5.0 s)", |b| {
        b.iter(|| rot_system_stick_slip::run(5.0).expect("runs"))
    });
    g.bench_function("simple_mechanical_system (1.0 s)", |b| {
        b.iter(|| simple_mechanical_system::run(1.0).expect("runs"))
    });
    g.bench_function("three_position_valve_actuator (5.0 s)", |b| {
        b.iter(|| three_position_valve_actuator::run(5.0).expect("runs"))
    });
    g.bench_function("translational_hardstop (6.0 s)", |b| {
        b.iter(|| translational_hardstop::run(6.0).expect("runs"))
    });
    g.bench_function("two_position_valve_actuator (4.0 s)", |b| {
        b.iter(|| two_position_valve_actuator::run(4.0).expect("runs"))
    });
    g.bench_function("variable_chamber_test_rig (3.0 s)", |b| {
        b.iter(|| variable_chamber_test_rig::run(3.0).expect("runs"))
    });
    g.finish();
}

criterion_group!(benches, demos);
criterion_main!(benches);
