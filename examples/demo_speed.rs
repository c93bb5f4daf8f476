//! Runs every demo once in-process (build, initialise, simulate; no file
//! output) and prints a table: stop time, wall time, how many times faster
//! than real time, and the solver's counters. The figures in README.md's
//! "Speed" section come from `cargo bench -p hydro --bench demos`; this
//! table is the quick look (`cargo run --release --example demo_speed`).
//! An optional argument runs only the demos whose name contains it.

use std::error::Error;
use std::io::Write;
use std::time::Instant;

use hydro::core::results::Results;
#[allow(dead_code)]
#[path = "circuit_3_way_valve_diff_cylinder.rs"]
mod circuit_3_way_valve_diff_cylinder;
#[allow(dead_code)]
#[path = "circuit_single_acting_cylinder.rs"]
mod circuit_single_acting_cylinder;
#[allow(dead_code)]
#[path = "closed_loop_actuator.rs"]
mod closed_loop_actuator;
#[allow(dead_code)]
#[path = "closed_loop_circuit_2_way_valve.rs"]
mod closed_loop_circuit_2_way_valve;
#[allow(dead_code)]
#[path = "closed_loop_circuit_4_way_valve_cust_cyl.rs"]
mod closed_loop_circuit_4_way_valve_cust_cyl;
#[allow(dead_code)]
#[path = "constant_chamber_test_rig.rs"]
mod constant_chamber_test_rig;
#[allow(dead_code)]
#[path = "cylinder_da_flexible_clamping.rs"]
mod cylinder_da_flexible_clamping;
#[allow(dead_code)]
#[path = "graetz_circuit.rs"]
mod graetz_circuit;
#[allow(dead_code)]
#[path = "hydraulic_flapper_nozzle_amplifier.rs"]
mod hydraulic_flapper_nozzle_amplifier;
#[allow(dead_code)]
#[path = "linkage_mechanism.rs"]
mod linkage_mechanism;
#[allow(dead_code)]
#[path = "power_unit_fixed_displacement_pump.rs"]
mod power_unit_fixed_displacement_pump;
#[allow(dead_code)]
#[path = "power_unit_pressure_red_valve.rs"]
mod power_unit_pressure_red_valve;
#[allow(dead_code)]
#[path = "rot_system_stick_slip.rs"]
mod rot_system_stick_slip;
#[allow(dead_code)]
#[path = "simple_mechanical_system.rs"]
mod simple_mechanical_system;
#[allow(dead_code)]
#[path = "three_position_valve_actuator.rs"]
mod three_position_valve_actuator;
#[allow(dead_code)]
#[path = "translational_hardstop.rs"]
mod translational_hardstop;
#[allow(dead_code)]
#[path = "two_position_valve_actuator.rs"]
mod two_position_valve_actuator;
#[allow(dead_code)]
#[path = "variable_chamber_test_rig.rs"]
mod variable_chamber_test_rig;

type Run = fn() -> Result<Results, Box<dyn Error>>;

/// Every demo with its stop time [s] and the call that runs it.
pub const DEMOS: &[(&str, f64, Run)] = &[
    ("circuit_3_way_valve_diff_cylinder", 3.0, || {
        circuit_3_way_valve_diff_cylinder::run(3.0)
    }),
    ("circuit_single_acting_cylinder", 5.0, || {
        circuit_single_acting_cylinder::run(5.0)
    }),
    ("closed_loop_actuator", 2.0, || {
        closed_loop_actuator::run(2.0)
    }),
    ("closed_loop_circuit_2_way_valve", 1.5, || {
        closed_loop_circuit_2_way_valve::run(1.5)
    }),
    ("closed_loop_circuit_4_way_valve_cust_cyl", 2.0, || {
        closed_loop_circuit_4_way_valve_cust_cyl::run(2.0)
    }),
    ("constant_chamber_test_rig", 0.5, || {
        constant_chamber_test_rig::run(true, 0.005)
    }),
    ("cylinder_da_flexible_clamping", 2.5, || {
        cylinder_da_flexible_clamping::run(2.5)
    }),
    ("graetz_circuit", 4.0, || graetz_circuit::run(4.0)),
    ("hydraulic_flapper_nozzle_amplifier", 2.0, || {
        hydraulic_flapper_nozzle_amplifier::run(2.0)
    }),
    ("linkage_mechanism", 2.0, || linkage_mechanism::run(2.0)),
    ("power_unit_fixed_displacement_pump", 5.0, || {
        power_unit_fixed_displacement_pump::run(5.0)
    }),
    ("power_unit_pressure_red_valve", 3.0, || {
        power_unit_pressure_red_valve::run(3.0)
    }),
    ("rot_system_stick_slip", 5.0, || {
        rot_system_stick_slip::run(5.0)
    }),
    ("simple_mechanical_system", 1.0, || {
        simple_mechanical_system::run(1.0)
    }),
    ("three_position_valve_actuator", 5.0, || {
        three_position_valve_actuator::run(5.0)
    }),
    ("translational_hardstop", 6.0, || {
        translational_hardstop::run(6.0)
    }),
    ("two_position_valve_actuator", 4.0, || {
        two_position_valve_actuator::run(4.0)
    }),
    ("variable_chamber_test_rig", 3.0, || {
        variable_chamber_test_rig::run(3.0)
    }),
];

fn main() -> Result<(), Box<dyn Error>> {
    match table(&mut std::io::stdout().lock()) {
        // a closed pipe (`demo_speed | head`) ends the table quietly
        Err(e)
            if e.downcast_ref::<std::io::Error>()
                .is_some_and(|e| e.kind() == std::io::ErrorKind::BrokenPipe) =>
        {
            Ok(())
        }
        other => other,
    }
}

/// Runs the demos that match the first argument and writes the table to `out`.
fn table(out: &mut impl Write) -> Result<(), Box<dyn Error>> {
    let filter = std::env::args().nth(1).unwrap_or_default();
    writeln!(
        out,
        "{:<42} {:>5} {:>9} {:>9} {:>7} {:>6} {:>6} {:>6} {:>5} {:>5} {:>7} {:>7}",
        "demo",
        "t1",
        "wall [s]",
        "x real",
        "steps",
        "etf",
        "ncf",
        "jac",
        "roots",
        "rest",
        "newton",
        "res"
    )?;
    for (name, t1, run) in DEMOS.iter().filter(|d| d.0.contains(&filter)) {
        let start = Instant::now();
        let r = run()?;
        let wall = start.elapsed().as_secs_f64();
        let s = &r.stats;
        writeln!(
            out,
            "{:<42} {:>5} {:>9.4} {:>9.0} {:>7} {:>6} {:>6} {:>6} {:>5} {:>5} {:>7} {:>7}",
            name,
            t1,
            wall,
            t1 / wall,
            s.steps,
            s.error_test_fails,
            s.step_newton_fails,
            s.jacobian_evals,
            s.roots,
            s.restarts,
            s.newton_iters,
            s.residual_evals
        )?;
    }
    Ok(())
}
