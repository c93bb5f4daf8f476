//! The open-centre 4-way valve demo with a cylinder built from elementary
//! blocks: the loop settles on its reference, at neutral both ports sit at
//! half the supply (a symmetrical bridge of equal turbulent orifices), and
//! the supply flow circulating to the tank is what the two bridge paths pass
//! by hand.

mod common;
#[allow(dead_code)]
#[path = "../examples/closed_loop_circuit_4_way_valve_cust_cyl.rs"]
mod demo;

use common::at;
use hydro::prelude::*;

#[test]
fn open_centre_bridge_settles_at_half_supply() {
    let r = demo::run(2.0).unwrap();
    for (t, reference) in [(0.9, 0.02), (1.9, -0.02)] {
        let x = at(&r, "position.P", t);
        assert!((x - reference).abs() < 1e-5, "t {t}: {x}");
        for port in ["valve.A.p", "valve.B.p"] {
            let p = at(&r, port, t);
            assert!(
                (p / (demo::SUPPLY / 2.0) - 1.0).abs() < 1e-3,
                "{port} at {t}: {p}"
            );
        }
        // P→A→T and P→B→T, each two orifices of A₀ = 50 mm²/5 mm·0.1 mm
        let rho = HydraulicFluid::default().properties().unwrap().rho;
        let a0 = 5e-5 / 5e-3 * demo::CENTRE_OPENING + 1e-12;
        let q_path = 0.7 * a0 * (2.0 * (demo::SUPPLY / 2.0) / rho).sqrt();
        let q = at(&r, "supply.q", t).abs();
        assert!(
            (q / (2.0 * q_path) - 1.0).abs() < 1e-3,
            "t {t}: {q} vs {}",
            2.0 * q_path
        );
    }
}
